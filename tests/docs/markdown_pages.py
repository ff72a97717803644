"""The Markdown pages of the tree and what they link to, as GitHub renders them: links
and images inline (`[text](target)`), by reference (`[id]: target`) and in HTML
(`<img src>`, `<a href>`), none inside code; headings as the anchors GitHub makes."""

import os
import pathlib
import re

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
CODE_SPAN = re.compile(r"(`+)(?:(?!\1).)+?\1")
INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+[\"'(][^)]*)?\)")
REFERENCE = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
HTML = re.compile(r"<(?:img|a)\b[^>]*?\b(?:src|href)\s*=\s*[\"']([^\"']*)[\"']", re.IGNORECASE)
HEADING = re.compile(r"^ {0,3}#{1,6}\s+(.*?)\s*#*\s*$")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def pages(root):
    """Every .md file under root, but not in hidden folders or the build and output trees."""
    root = pathlib.Path(root)
    found = []
    for folder, subfolders, files in os.walk(root):
        here = pathlib.Path(folder)
        subfolders[:] = sorted(
            d for d in subfolders
            if not d.startswith(".") and not (here == root and d in ("build", "out")))
        found += [here / f for f in sorted(files) if f.endswith(".md")]
    return found


def prose_lines(text):
    """(line number, line) of every line outside fenced code."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        opening = FENCE.match(line)
        if fence is None and opening:
            fence = opening.group(1)
            continue
        if fence is not None:
            if line.strip().startswith(fence[0] * len(fence)) and not line.strip().strip(fence[0]):
                fence = None
            continue
        yield number, line


def links(text):
    """(line number, target) of every link and image target in the page's prose."""
    for number, line in prose_lines(text):
        line = CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)
        for pattern in (INLINE, REFERENCE, HTML):
            for match in pattern.finditer(line):
                yield number, match.group(1).strip("<>")


def slug(heading):
    """GitHub's anchor for a heading: lower case, markup and punctuation dropped, spaces to -."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link keeps its text
    text = re.sub(r"<[^>]+>", "", text).replace("`", "").lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(text):
    """Every anchor the page's headings make (a repeated heading gets -1, -2, ...)."""
    made, seen = set(), {}
    for _, line in prose_lines(text):
        heading = HEADING.match(line)
        if not heading:
            continue
        base = slug(heading.group(1))
        count = seen.get(base, 0)
        seen[base] = count + 1
        made.add(base if count == 0 else f"{base}-{count}")
    return made


def broken_links(root, page):
    """'page:line: target: why' for every relative link of `page` that does not resolve."""
    root = pathlib.Path(root)
    text = page.read_text(encoding="utf-8")
    broken = []
    for number, target in links(text):
        if SCHEME.match(target) or target.startswith("//"):
            continue  # a web address
        path, _, fragment = target.partition("#")
        if path.startswith("/"):
            file = root / path.lstrip("/")  # GitHub resolves / to the repository's root
        else:
            file = page.parent / path if path else page
        where = f"{page.relative_to(root)}:{number}: {target}"
        if not file.exists():
            broken.append(f"{where}: no such file")
        elif fragment and file.suffix == ".md" and fragment not in anchors(file.read_text(encoding="utf-8")):
            broken.append(f"{where}: {file.name} has no heading with anchor #{fragment}")
    return broken
