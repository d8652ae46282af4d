#!/usr/bin/env python3
"""Checks the repository's Markdown: every relative link resolves, and hand-written pages cite
only what is in the repository.

For every tracked *.md file (or the files given):
  - every relative link [text](target) or ![alt](target), and every reference definition
    [label]: target, must name a file or folder inside the repository; a #fragment on a Markdown
    target must be one of its headings (GitHub's anchors), a bare #fragment one of the page's own;
and for the hand-written ones (not the generated reports listed in GENERATED):
  - a path in inline code that starts with a top-level folder (`lib/fsq/oracle/oracle.hpp`) must
    exist, unless it is a pattern (figNN, *, <layer>, {md,json}, NAME, ...) or a program built
    from an existing folder (`tools/reference/fsq_flat_reference`);
  - no "issue N", no PAPER_NOTES, no DESIGN.md: references that do not resolve in the repository.
Fenced code blocks are not checked (they hold commands and sample output). Exit 0 when clean,
1 with one line FILE:LINE: problem per finding.

  python3 tools/check_links.py            # the whole repository
  python3 tools/check_links.py README.md docs/*.md
"""
import os
import re
import subprocess
import sys
import unicodedata

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

# Written by programs (their headers name the command); fixed by regenerating, not by hand.
GENERATED = {
    "plots/work_precision.md",            # fsq bench
    "reference_data/table1.md",           # fsq table1
    "reference_data/table2.md",           # fsq table2
    "reference_data/sph/table2_drift.md",  # fsq-sph-validate table2
}
GENERATED_PREFIXES = ("docs/accuracy/sharpness",)  # fsq_sharpness

TOP_FOLDERS = ("lib", "apps", "bench", "tests", "tools", "scenes", "plots", "reference_data", "docs", ".ci",
               "python", "examples")
PATTERN_MARKS = ("*", "<", ">", "{", "}", "NN", "NAME", "FILE", "DIR", "...", "…", "$", "%")

INLINE_LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE_DEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
CODE_PATH = re.compile(r"^(?:\./)?((?:%s)/[A-Za-z0-9_.+/-]*)" % "|".join(re.escape(t) for t in TOP_FOLDERS))
FORBIDDEN = [
    (re.compile(r"\bissues? #?\d+", re.IGNORECASE), "an issue number"),
    (re.compile(r"PAPER_NOTES"), "PAPER_NOTES (not in the repository)"),
    (re.compile(r"\bDESIGN(?:\.md)?\b"), "DESIGN.md (not in the repository)"),
]
FENCE = re.compile(r"^\s{0,3}(```|~~~)")
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")


def tracked_markdown():
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "--cached", "--others", "--exclude-standard",
                              "*.md"], check=True,
                             capture_output=True, text=True).stdout
        files = sorted(set(f for f in out.splitlines() if f))
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    found = []
    for d, subdirs, names in os.walk(ROOT):
        subdirs[:] = [s for s in subdirs if s not in (".git", "build")]
        found += [os.path.relpath(os.path.join(d, n), ROOT) for n in names if n.endswith(".md")]
    return sorted(found)


def built_program(path):
    """A program built from a source folder (`tools/reference/fsq_flat_reference`): it lives in the
    build tree (build/<preset>/...), so only its folder and an extension-less name are checked."""
    folder, name = os.path.split(path)
    return bool(name) and "." not in name and os.path.isdir(os.path.join(ROOT, folder))


def is_generated(rel):
    return rel in GENERATED or rel.startswith(GENERATED_PREFIXES)


def slug(heading):
    """GitHub's anchor for a heading: lower case, markup dropped, punctuation removed, spaces to -."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links: their text
    text = text.replace("`", "").replace("*", "").replace("\\", "")
    text = text.strip().lower()
    out = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in "-_" or ch == " " or cat[0] in "LN" or cat == "Mn":
            out.append("-" if ch == " " else ch)
    return "".join(out)


def lines_outside_fences(text):
    """(line number, line) for the lines that are not inside fenced code blocks."""
    inside = None
    for number, line in enumerate(text.splitlines(), 1):
        m = FENCE.match(line)
        if m:
            if inside is None:
                inside = m.group(1)
                continue
            if line.strip().startswith(inside):
                inside = None
                continue
        if inside is None:
            yield number, line


_anchor_cache = {}


def anchors(path):
    if path not in _anchor_cache:
        seen, result = {}, set()
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for _, line in lines_outside_fences(text):
            m = HEADING.match(line)
            if not m:
                continue
            base = slug(m.group(2))
            n = seen.get(base, 0)
            seen[base] = n + 1
            result.add(base if n == 0 else "%s-%d" % (base, n))
        for m in re.finditer(r"<a\s+(?:name|id)=\"([^\"]+)\"", text):
            result.add(m.group(1))
        _anchor_cache[path] = result
    return _anchor_cache[path]


def check_link(rel, target, problems, where):
    if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("//"):
        return  # an absolute URL (https:, mailto:)
    path_part, _, fragment = target.partition("#")
    here = os.path.dirname(os.path.join(ROOT, rel))
    resolved = os.path.normpath(os.path.join(here, path_part)) if path_part else os.path.join(ROOT, rel)
    if os.path.commonpath([resolved, ROOT]) != ROOT:
        problems.append("%s: link %s leaves the repository" % (where, target))
        return
    if not os.path.exists(resolved):
        problems.append("%s: link %s: no such file" % (where, target))
        return
    if fragment and resolved.endswith(".md") and fragment not in anchors(resolved):
        problems.append("%s: link %s: no heading #%s in %s" % (where, target, fragment,
                                                                 os.path.relpath(resolved, ROOT)))


def check_file(rel, problems):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        text = f.read()
    links = 0
    hand_written = not is_generated(rel)
    for number, line in lines_outside_fences(text):
        where = "%s:%d" % (rel, number)
        spans = [m.group(2).strip() for m in CODE_SPAN.finditer(line)]
        prose = CODE_SPAN.sub("``", line)
        for m in INLINE_LINK.finditer(prose):
            links += 1
            check_link(rel, m.group(1), problems, where)
        m = REFERENCE_DEF.match(prose)
        if m:
            links += 1
            check_link(rel, m.group(1), problems, where)
        if not hand_written:
            continue
        for pattern, what in FORBIDDEN:
            if pattern.search(line):
                problems.append("%s: cites %s" % (where, what))
        for span in spans:
            m = CODE_PATH.match(span)
            if not m or any(mark in span for mark in PATTERN_MARKS):
                continue
            path = m.group(1).rstrip(".,:;)")
            if not os.path.exists(os.path.join(ROOT, path)) and not built_program(path):
                problems.append("%s: `%s`: no such file in the repository" % (where, span))
    return links


def main(argv):
    files = [os.path.relpath(os.path.abspath(a), ROOT) for a in argv] if argv else tracked_markdown()
    problems, links = [], 0
    for rel in files:
        links += check_file(rel, problems)
    for p in problems:
        print(p)
    print("check_links: %d files, %d links, %d problems" % (len(files), links, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
