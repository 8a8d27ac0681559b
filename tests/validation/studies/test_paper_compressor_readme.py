"""The README's figure of study `paper-compressor`: every image the README links is a file of the
repository, the README shows the study's figure, and that figure is what its module promises -- a
small SVG whose text is text (searchable, diffable), with one panel per configuration and the four
startup unbalances of each, and no time stamp (redrawing the same runs gives the same file). How it
is redrawn from a report folder is tested with the study's run files in
test_paper_compressor_resume.py."""

import re
import xml.etree.ElementTree as ET
from pathlib import Path

from tpjb.validation.studies.compressor.paper_compressor import ROLE_CASES
from tpjb.validation.studies.compressor.paper_compressor_readme import FIGURE

ROOT = Path(__file__).resolve().parents[3]
README = ROOT / "README.md"
MAX_BYTES = 400_000
SVG = "{http://www.w3.org/2000/svg}"


def image_links(markdown: str) -> list[str]:
    """Targets of ![alt](target "title") and <img src="target"> in a markdown text."""
    links = re.findall(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)", markdown)
    return links + re.findall(r"<img\s[^>]*src=\"([^\"]+)\"", markdown)


def test_image_links_are_read_from_markdown():
    text = '![a](x/y.svg) text ![b](<z.png> "t") <img alt="c" src="w.svg"> [not](n.svg)'
    assert image_links(text) == ["x/y.svg", "z.png", "w.svg"]


def test_every_readme_image_is_a_file_of_the_repository():
    links = [u for u in image_links(README.read_text()) if not re.match(r"^[a-z]+:", u)]
    missing = [u for u in links if not (README.parent / u).resolve().is_file()]
    assert not missing, missing
    outside = [u for u in links if ROOT not in (README.parent / u).resolve().parents]
    assert not outside, outside


def test_the_readme_shows_the_paper_compressor_figure():
    links = {(README.parent / u).resolve() for u in image_links(README.read_text())}
    assert FIGURE.resolve() in links, f"README.md has no image link to {FIGURE.relative_to(ROOT)}"


def test_the_figure_is_a_small_svg_with_text_panels_and_no_date():
    data = FIGURE.read_bytes()
    assert len(data) < MAX_BYTES
    root = ET.fromstring(data)
    assert root.tag == f"{SVG}svg"
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert texts, "glyphs drawn as paths: svg.fonttype is not 'none'"
    for role, case in ROLE_CASES.items():
        assert f"{role} ({case})" in texts
    for amount in (5, 10, 15, 20):
        assert sum(t.startswith(f"{amount} oz in") for t in texts) == len(ROLE_CASES), amount
    assert b"<dc:date>" not in data
