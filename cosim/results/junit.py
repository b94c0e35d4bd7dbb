"""JUnit XML for CI: one <testcase> per (variation, agent).

classname = the scenario family, name = "variation@agent". A run whose expectations are not met
gets a <failure> listing them; a run that crashed (outcome 'error', not expected) gets an <error>
with its cause and SUMO's log tail instead. <system-out> holds the outcome and key metrics.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

from cosim.results.results_file import atomic_write_text

# What XML 1.0 cannot hold (control characters such as a message's ANSI colours, lone
# surrogates): written raw they leave a file no JUnit reader parses.
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _xml_text(text: str) -> str:
    """text with each character XML cannot hold written as its Python escape."""
    return _NOT_XML.sub(
        lambda m: m.group().encode("unicode_escape", "backslashreplace").decode(), text
    )


KEY_METRICS = (
    "progress_m",
    "route_completion",
    "collisions",
    "off_road_s",
    "red_light_violations",
    "stop_sign_violations",
    "stuck_s",
    "min_ttc_s",
)


def _system_out(r: dict[str, Any]) -> str:
    lines = [
        f"outcome: {r['outcome']}",
        f"expectations_met: {str(bool(r.get('expectations_met'))).lower()}",
    ]
    if "ended_by" in r:
        lines.append(f"ended_by: {r['ended_by']}")
    metrics = r.get("metrics") or {}
    lines += [f"{k}: {metrics[k]}" for k in KEY_METRICS if k in metrics]
    if r.get("parameters"):
        lines.append(f"parameters: {r['parameters']}")
    return "\n".join(lines) + "\n"


def _testcase(r: dict[str, Any]) -> tuple[ET.Element, str]:
    """The element and its status: 'passed', 'failure' or 'error'."""
    case = ET.Element(
        "testcase",
        classname=str(r.get("family") or r.get("scenario") or r["name"]),
        name=f"{r['name']}@{r['agent']}",
        time=f"{float(r.get('wall_time_s') or 0.0):.3f}",
    )
    status = "passed"
    if not r.get("expectations_met"):
        failures = list(r.get("expectation_failures") or [])
        if r["outcome"] == "error":
            status = "error"
            cause = str(r.get("error") or "; ".join(failures) or "run failed")
            el = ET.SubElement(case, "error", message=cause, type=cause.split(":")[0])
            el.text = "\n".join([cause, *r.get("sumo_log_tail", [])])
        else:
            status = "failure"
            message = "; ".join(failures) or f"outcome {r['outcome']}"
            el = ET.SubElement(case, "failure", message=message, type="expectation")
            el.text = "\n".join(failures or [message])
    ET.SubElement(case, "system-out").text = _system_out(r)
    return case, status


def junit_tree(records: list[dict[str, Any]], suite_name: str = "cosim") -> ET.ElementTree:
    ordered = sorted(records, key=lambda r: (r.get("family") or "", r["name"], r["agent"]))
    cases = [_testcase(r) for r in ordered]
    counts = {
        "tests": str(len(cases)),
        "failures": str(sum(s == "failure" for _, s in cases)),
        "errors": str(sum(s == "error" for _, s in cases)),
        "skipped": "0",
        "time": f"{sum(float(r.get('wall_time_s') or 0.0) for r in records):.3f}",
    }
    root = ET.Element("testsuites", name=suite_name, **counts)
    suite = ET.SubElement(root, "testsuite", name=suite_name, **counts)
    suite.extend(case for case, _ in cases)
    for el in root.iter():  # names, causes and SUMO's log lines may hold any character
        el.text = _xml_text(el.text) if el.text else el.text
        for key, value in el.items():
            el.set(key, _xml_text(value))
    ET.indent(root)
    return ET.ElementTree(root)


def write_junit(records: list[dict[str, Any]], path: Path, suite_name: str = "cosim") -> Path:
    text = ET.tostring(junit_tree(records, suite_name).getroot(), encoding="unicode")
    atomic_write_text(Path(path), '<?xml version="1.0" encoding="utf-8"?>\n' + text + "\n")
    return Path(path)
