"""The examples of python/examples run as written (small budgets, in this process) and print
what they claim: equal evaluations, the three optimizers' table, the drawn grid plan, the
crayfish rules' pull toward the origin; and the README's Python section runs as written. About 2.5 s (mostly importing SciPy and Matplotlib)."""
import re
import runpy
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "python" / "examples"


def run_example(name, args, monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", [name] + [str(a) for a in args])
    runpy.run_path(str(EXAMPLES / name), run_name="__main__")
    return capsys.readouterr().out


def test_mcoa_against_scipy_at_equal_evaluations(monkeypatch, capsys):
    pytest.importorskip("scipy")
    out = run_example("mcoa_vs_scipy.py", ["--runs", 2, "--maxiter", 10, "--dim", 4], monkeypatch, capsys)
    rows = [line.split("|") for line in out.splitlines() if line.startswith("| 1 ") or line.startswith("| 2 ")]
    assert len(rows) == 2
    for row in rows:
        de, mine = (int(n) for n in row[2].split("/"))
        assert de == 11 * 60 and 0 < mine <= de  # DE: (maxiter + 1) x popsize 15 x d points


def test_the_paper_table_for_three_optimizers(monkeypatch, capsys):
    pytest.importorskip("scipy")
    out = run_example("paper_uav_table.py", ["--runs", 2, "--budget", "evals=600", "--iterations", 100], monkeypatch, capsys)
    rows = [line for line in out.splitlines() if line.startswith("| MCOA") or line.startswith("| COA") or
            line.startswith("| GWO")]
    assert len(rows) == 3 and all(int(r.split("|")[-3]) <= 600 for r in rows)


def test_a_grid_plan_drawn(monkeypatch, capsys, tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "plan.png"
    out = run_example("plan_grid.py", ["--scenario", "grid20", "--time", 0.2, "--out", png], monkeypatch, capsys)
    assert "Exact solution" in out and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000


def test_the_readme_python_section_runs_as_written(capsys):
    text = (SOURCE_DIR / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    section = section[:section.index("\n## ", 1)]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks and "/usr/bin/python3 -c \"import ompl_mcoa" in section
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})
    assert "J1" in capsys.readouterr().out


def test_the_crayfish_rules_are_drawn_to_the_origin_and_pso_is_not(monkeypatch, capsys):
    out = run_example("origin_bias.py", ["--runs", 2, "--evaluations", 1500, "--algorithms", "MCOA,PSO"],
                      monkeypatch, capsys)
    rows = {r.split("|")[1].strip(): [float(v) for v in r.split("|")[2:5]]
            for r in out.splitlines() if r.startswith("| MCOA") or r.startswith("| PSO")}
    mcoa, pso = rows["MCOA"], rows["PSO"]
    assert mcoa[0] < 1e-6 * mcoa[1] and mcoa[0] < 1e-6 * mcoa[2]  # far closer at the origin than off it
    assert max(pso) < 100 * min(pso) and max(pso) < mcoa[1]  # translation-invariant, and ahead off the origin
