"""Tests that every relative link and image in every Markdown page of the tree resolves:
the file exists and, for a #fragment into a page, that page has the heading."""

import os
import pathlib

import markdown_pages

SOURCE = pathlib.Path(os.environ["WMRSIM_SOURCE_DIR"])


def test_every_relative_link_resolves():
    pages = markdown_pages.pages(SOURCE)
    assert SOURCE / "README.md" in pages
    broken = [b for page in pages for b in markdown_pages.broken_links(SOURCE, page)]
    assert broken == []


def test_the_front_page_links_every_topic_page():
    # The README is the front door: each page that moved out of it is one link away.
    linked = {target.partition("#")[0]
              for _, target in markdown_pages.links((SOURCE / "README.md").read_text())}
    for page in ["tools/cli/README.md", "tools/report/README.md", "scenarios/README.md",
                 "scenarios/REFERENCE.md", "scenarios/sweeps/README.md", "robots/README.md",
                 "sim/PHYSICS.md", "controller/README.md", "render/README.md",
                 "tools/examples/README.md", "tools/python/README.md", "tests/bench/README.md",
                 "tests/README.md"]:
        assert page in linked, page


def test_links_in_code_are_not_links_and_anchors_follow_github():
    page = ("# Top `level`\n"
            "[a](x.md) `[b](y.md)` ![c](img/z.png \"title\")\n"
            "```yaml\n# not a heading\n[d](w.md)\n```\n"
            "[e]: <ref.md>\n<img src=\"p.png\" width=\"49%\">\n"
            "## check: the CI gate\n## log.csv columns\n## Top level\n")
    assert [t for _, t in markdown_pages.links(page)] == ["x.md", "img/z.png", "ref.md", "p.png"]
    assert markdown_pages.anchors(page) == {"top-level", "check-the-ci-gate", "logcsv-columns",
                                            "top-level-1"}


def test_a_missing_file_and_a_missing_heading_are_reported(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "page.md").write_text("# Here\n")
    readme = tmp_path / "README.md"
    readme.write_text("[ok](sub/page.md#here) [web](https://example.org/x.md) [self](#top)\n"
                      "# Top\n[gone](sub/gone.md)\n[no anchor](sub/page.md#there)\n")
    assert markdown_pages.broken_links(tmp_path, readme) == [
        "README.md:3: sub/gone.md: no such file",
        "README.md:4: sub/page.md#there: page.md has no heading with anchor #there",
    ]
