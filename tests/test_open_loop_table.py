"""The open-loop table in the paper's units: ours converted from input pixels to 0.2 m pixels,
the paper's published rows beside ours."""

from agent.eval_open_loop import PAPER_OPEN_LOOP_PX, table_markdown


def _results(m_per_px: float, l2_px: list[float]) -> dict:
    to_paper = m_per_px / 0.2
    set_ = {
        "examples": 7,
        "mean_l2_px": l2_px,
        "mean_l2_paper_px": [x * to_paper for x in l2_px],
    }
    return {
        "split": "val",
        "weights": {"w/m4.pt": {"preset": "M4", "unperturbed": set_, "perturbed": set_}},
    }


def test_table_holds_ours_in_paper_pixels_and_the_papers_rows():
    ours_px = [0.5 * (k + 1) for k in range(10)]
    text = table_markdown(_results(0.4, ours_px))
    lines = text.splitlines()
    ours = [ln for ln in lines if ln.startswith("| ours M4 (m4.pt)")]
    assert len(ours) == 2  # one per set
    cells = [c.strip() for c in ours[0].strip("|").split("|")]
    assert cells[1] == "7"
    # 0.5 px of 0.4 m is 1.0 px of 0.2 m
    assert [float(c) for c in cells[2:]] == [1.0 * (k + 1) for k in range(10)]
    paper_m4 = next(ln for ln in lines if ln.startswith("| paper M4"))
    assert "0.39" in paper_m4 and "4.14" in paper_m4
    for name, rows in PAPER_OPEN_LOOP_PX.items():
        assert f"**{name}**" in text
        for preset in rows:
            assert sum(ln.startswith(f"| paper {preset} |") for ln in lines) >= 1
