"""Every link and image in the project's Markdown resolves: each relative path names a file or
folder of the checkout, and each `#anchor` a heading of the page it points into (as a code host
makes anchors: lower case, punctuation dropped, spaces as hyphens). Links to the web are not
fetched (CI has no network but the registries).

Usage: python3 .ci/check-links.py   (from anywhere; prints one line per broken link, exit 1)
"""

import os
import re
import sys
from urllib.parse import unquote

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = {"target", "node_modules", "dist", ".git", "fuzz/target"}
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def slug(text):
    text = re.sub(r"`|\*\*|\*|_(?=\w)|(?<=\w)_", "", text)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"[^\w\- ]", "", text.strip().lower())
    return text.replace(" ", "-")


def pages():
    for folder, dirs, files in os.walk(ROOT):
        rel = os.path.relpath(folder, ROOT)
        dirs[:] = [d for d in dirs if d not in SKIP and os.path.join(rel, d).lstrip("./") not in SKIP]
        for f in files:
            if f.endswith(".md"):
                yield os.path.join(folder, f)


def anchors(path, cache={}):
    if path not in cache:
        seen, out, fenced = {}, set(), False
        for line in open(path, encoding="utf-8"):
            if line.startswith("```"):
                fenced = not fenced
            m = None if fenced else HEADING.match(line)
            if m:
                s = slug(m.group(2))
                n = seen.get(s, 0)
                seen[s] = n + 1
                out.add(s if n == 0 else "%s-%d" % (s, n))
        cache[path] = out
    return cache[path]


def links(path):
    fenced = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        line = re.sub(r"`[^`]*`", "", line)
        for m in LINK.finditer(line):
            yield number, m.group(1)


def main():
    broken = 0
    for page in sorted(pages()):
        for number, target in links(page):
            if re.match(r"^[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(page), unquote(file))) if file else page
            where = "%s:%d: %s" % (os.path.relpath(page, ROOT), number, target)
            if not os.path.exists(dest):
                print("%s: no such file" % where)
                broken += 1
            elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                print("%s: no heading makes #%s" % (where, anchor))
                broken += 1
    if broken:
        print("%d broken links" % broken)
        return 1
    print("every link and image resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main())
