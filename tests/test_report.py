"""The HTML report (`snakemake --report results/report.html`, issue 16 item 3) of the session's
smoke workflow run (conftest.smoke_run: no second workflow run).

Checked: the page exists; every figure of `all` (every PNG the smoke run wrote to
results/figures/, a fresh directory, so exactly `all`'s figures) is an entry under its thesis
number, its embedded data is the file byte for byte and its label and caption name the preset
and the seeds; the claims (per chapter and the ledger), the calibration table and the cost table are
in it; every link of the page resolves (embedded data, in-page JavaScript or anchors, or a file
next to the page). Then Debian's chromium opens the page headless, walks every
category/subcategory and shows every figure, and the DOM after the scripts ran must list each
figure and hold a decoded image (naturalWidth > 0) and its caption: the page renders, not only
parses. Without chromium (no root to install it) that part is skipped, with the reason.
"""

from __future__ import annotations

import base64
import json
import re
import shutil
import subprocess
import time

import pytest
from conftest import snakemake

from workflow import claims_ledger, reporting

pytestmark = pytest.mark.slow
BROWSER = shutil.which("chromium")


@pytest.fixture(scope="module")
def report(smoke_run):
    work, r = smoke_run
    assert r.returncode == 0, r.stderr[-3000:]
    t0 = time.time()
    rr = snakemake("--report", "results/report.html", "--config", "preset=smoke",
                   "--directory", str(work), timeout=600)
    assert rr.returncode == 0, rr.stderr[-3000:]
    page = work / "results/report.html"
    assert page.exists() and page.stat().st_size > 100_000
    print(f"report built in {time.time() - t0:.1f} s")
    return work, page, page.read_text()


def embedded(html: str, name: str):
    """The JSON the report embeds as ``var <name> = ...;`` in ``<script id="<name>">``."""
    m = re.search(rf'<script id="{name}">\s*var {name} = (.*?);\s*</script>', html, re.S)
    assert m, f"no embedded {name}"
    return json.loads(m.group(1))


def figures_of_all(work):
    figs = sorted((work / "results/figures").glob("*.png"))
    assert len(figs) >= 15, figs  # smoke: the compression figure, 6-6, 6-7 and 7-xx
    return [f"results/figures/{f.name}" for f in figs]


def thesis_number(name: str) -> str | None:
    m = re.fullmatch(r"fig_(\d+)_(\d+)\.png", name)
    return f"Fig {m.group(1)}-{m.group(2)}" if m else None


def test_every_figure_of_all_is_in_the_report_under_its_number(report):
    work, _, html = report
    results = embedded(html, "results")
    categories = embedded(html, "categories")
    in_category = {p: (c, s) for c, subs in categories.items() for s, ps in subs.items()
                   for p in ps}
    for path in figures_of_all(work):
        assert path in results, f"{path} missing from the report"
        res = results[path]
        assert res["mime_type"] == "image/png"
        head, data = res["data_uri"].split(",", 1)
        assert head.startswith("data:image/png;") and head.endswith(";base64"), head
        assert base64.b64decode(data) == (work / path).read_bytes()
        label = res["labels"]["figure"]
        name, prov = label.split(reporting.SEP, 1)
        number = thesis_number(res["filename"])
        if number:
            assert name == f"{number}: {res['filename']}"
            chapter = "ch" + number.split()[1].split("-")[0]
            if chapter in reporting.CATEGORIES:
                assert in_category[path] == (reporting.category(chapter), "Figures")
        assert prov.startswith("preset smoke, seeds ") and re.search(r"seeds \d", prov), prov
        assert "smoke" in res["caption"] and prov.split(", runs")[0] in res["caption"]


def test_claims_calibration_and_cost_tables_are_in_the_report(report):
    work, _, html = report
    results = embedded(html, "results")
    tables = [*claims_ledger.CHAPTER_CLAIMS.values(), claims_ledger.LEDGER,
              "results/calibration/materials.csv", "results/tables/ch7_cost.csv",
              "results/tables/table_7_4.csv", "results/tables/viscosity_6_3.csv"]
    for path in tables:
        assert path in results, f"{path} missing from the report"
        data = results[path]["data_uri"].split(",", 1)[1]
        assert base64.b64decode(data) == (work / path).read_bytes()
        assert results[path]["caption"]
    categories = embedded(html, "categories")
    for chapter, path in claims_ledger.CHAPTER_CLAIMS.items():
        assert path in categories[reporting.category(chapter)]["Claims"]
    assert "pass" in base64.b64decode(
        results[claims_ledger.LEDGER]["data_uri"].split(",", 1)[1]).decode().splitlines()[0]


def test_every_link_of_the_report_resolves(report):
    work, page, html = report
    # attributes in the page and in the embedded captions (JSON-escaped quotes)
    links = re.findall(r'(?:href|src)=\\?"([^"\\]*)', html)
    assert links
    bad = [u for u in links if not (u.startswith(("data:", "javascript:", "#", "https://"))
                                    or u == "" or (page.parent / u).exists())]
    assert bad == []


@pytest.mark.skipif(BROWSER is None, reason="Debian's chromium is not installed "
                    "(`make test` installs it when it can: scripts/setup.sh WITH_BROWSER=1)")
def test_report_renders_in_a_headless_browser(report, tmp_path):
    work, page, html = report
    figures = figures_of_all(work)
    # walk the page as a reader would: every subcategory, then every figure shown with its
    # caption; record what the DOM holds after React rendered each view
    walk = """<script>
window.addEventListener("load", function () {
  var views = [];
  Object.keys(categories).forEach(function (c) {
    Object.keys(categories[c]).forEach(function (s) {
      // back to the menu first, as a reader clicks: the list is built when it is mounted
      views.push({navbarMode: "menu"});
      views.push({navbarMode: "subcategory", category: c, subcategory: s});
    });
  });
  FIGURES.forEach(function (p) {
    views.push({navbarMode: "resultinfo", resultPath: p, content: "img",
                contentPath: results[p].data_uri});
  });
  var seen = [];
  function step(i) {
    if (i >= views.length) {
      var pre = document.createElement("pre");
      pre.id = "walk";
      pre.textContent = JSON.stringify(seen);
      document.body.appendChild(pre);
      return;
    }
    app.setView(views[i]);
    setTimeout(function () {
      var img = document.querySelector("#app img[src^='data:image/png']");
      seen.push({view: views[i], text: document.querySelector("#app").textContent,
                 img: img ? img.naturalWidth : 0});
      step(i + 1);
    }, 300);
  }
  setTimeout(function () { step(0); }, 500);
});
</script>""".replace("FIGURES", json.dumps(figures))
    walked = tmp_path / "report_walk.html"
    head, tail = html.rsplit("</body>", 1)  # the page's own (package sources hold others)
    walked.write_text(head + walk + "</body>" + tail)
    t0 = time.time()
    r = subprocess.run([BROWSER, "--headless", "--no-sandbox", "--disable-gpu",
                        "--disable-background-networking", "--disable-component-update",
                        "--disable-sync", "--no-first-run", "--disable-extensions",
                        f"--user-data-dir={tmp_path / 'profile'}",
                        "--virtual-time-budget=60000", "--dump-dom", walked.as_uri()],
                       capture_output=True, text=True, timeout=300)
    print(f"chromium: {time.time() - t0:.1f} s")
    m = re.search(r'<pre id="walk">(.*?)</pre>', r.stdout, re.S)
    assert m, (r.stdout[-2000:], r.stderr[-2000:])
    import html as html_mod

    seen = json.loads(html_mod.unescape(m.group(1)))
    subs = [v for v in seen if v["view"]["navbarMode"] == "subcategory"]
    assert subs and all(v["view"]["category"] in v["text"] for v in subs)
    lists = " ".join(v["text"] for v in subs)
    shown = {v["view"]["resultPath"]: v for v in seen
             if v["view"]["navbarMode"] == "resultinfo"}
    for path in figures:
        name = path.rsplit("/", 1)[1]
        assert name in lists, f"{name} not listed in any category"
        number = thesis_number(name)
        if number:
            assert number in lists
        assert shown[path]["img"] > 0, f"{name}: image not decoded"
        assert "smoke" in shown[path]["text"] and "seeds" in shown[path]["text"]
