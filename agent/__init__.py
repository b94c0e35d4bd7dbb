"""agent: the learned ChauffeurNet driving model (the only package that imports torch)."""
