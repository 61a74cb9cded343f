"""Every link and image in the project's Markdown resolves: each relative path names a file or
folder of the checkout, and each `#anchor` a heading of the page it points into (as a code host
makes anchors: lower case, punctuation dropped, spaces as hyphens). Links to the web are not
fetched (CI has no network but the registries).

With --book DIR it checks the web book scripts/build-guide.sh built instead: every relative
href and src of its HTML names a file in it, and every #anchor an id on the page it points into.

Usage: python3 .ci/check-links.py [--book DIR]   (prints one line per broken link, exit 1)
"""

import os
import re
import sys
from html.parser import HTMLParser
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


class Page(HTMLParser):
    """The links (href, src) and the ids of one HTML page."""

    def __init__(self, path):
        super().__init__()
        self.targets, self.ids = [], set()
        self.feed(open(path, encoding="utf-8").read())

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name == "id" and value:
                self.ids.add(value)
            elif name in ("href", "src") and value:
                self.targets.append((self.getpos()[0], value))


def book(root):
    parsed, broken, count = {}, 0, 0

    def page(path):
        if path not in parsed:
            parsed[path] = Page(path)
        return parsed[path]

    for folder, _, files in os.walk(root):
        for f in sorted(files):
            # mdBook's 404 page is served by a host for any missing path, so its links start
            # from the site's root on purpose.
            if not f.endswith(".html") or f == "404.html":
                continue
            path = os.path.join(folder, f)
            count += 1
            for number, target in page(path).targets:
                if re.match(r"^[a-z]+:", target) or target.startswith("//"):
                    continue
                file, _, anchor = target.partition("#")
                file = file.partition("?")[0]
                dest = os.path.normpath(os.path.join(folder, unquote(file))) if file else path
                if os.path.isdir(dest):
                    dest = os.path.join(dest, "index.html")
                where = "%s:%d: %s" % (os.path.relpath(path, root), number, target)
                if not os.path.isfile(dest):
                    print("%s: no such file" % where)
                    broken += 1
                elif anchor and dest.endswith(".html") and unquote(anchor) not in page(dest).ids:
                    print("%s: no id #%s on the page" % (where, anchor))
                    broken += 1
    if count == 0:
        print("no HTML pages in %s" % root)
        return 1
    if broken:
        print("%d broken links in the book" % broken)
        return 1
    print("every link and image of the book's %d pages resolves" % count)
    return 0


def main():
    if sys.argv[1:2] == ["--book"] and len(sys.argv) == 3:
        return book(sys.argv[2])
    if sys.argv[1:]:
        print("usage: check-links.py [--book DIR]")
        return 2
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
