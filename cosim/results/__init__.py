"""What a run leaves: results.json and the run records, the regression against a baseline, JUnit
XML, each run's trace, the HTML report, videos and rendered frames of the ego view, and the end
of `cosim run` that writes them.
"""
