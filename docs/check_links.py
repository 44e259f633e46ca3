#!/usr/bin/python3
"""Checks every local link and image of a built site: each href and src of every HTML page
must name a file of the site, and each '#anchor' an id (or a name) in that file.

    docs/check_links.py SITE_DIR

404.html is left out: mkdocs writes it with links from the server's root, for a server to
send at any depth. Links with a scheme (https:, mailto:, ...) are not followed; the theme's own footer has some,
and the pages' sources are checked for them separately (tests/docs_check.sh). Prints every
broken link with its page and exits 1 if there is one.
"""
import html.parser
import os
import sys
import urllib.parse


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.targets, self.anchors = [], set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key) and (key == "id" or tag == "a"):
                self.anchors.add(a[key])
        for key in ("href", "src"):
            if a.get(key) is not None and not (tag == "link" and a.get("rel") in ("canonical",)):
                self.targets.append((tag, a[key]))


def parse(path, cache):
    if path not in cache:
        page = Page()
        with open(path, encoding="utf-8", errors="replace") as f:
            page.feed(f.read())
        cache[path] = page
    return cache[path]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    site = os.path.abspath(sys.argv[1])
    cache, broken, checked = {}, [], 0
    for folder, _, files in os.walk(site):
        for name in sorted(files):
            if not name.endswith(".html") or (name == "404.html" and folder == site):
                continue
            page_path = os.path.join(folder, name)
            for tag, target in parse(page_path, cache).targets:
                url = urllib.parse.urlsplit(target)
                if url.scheme or url.netloc or target.startswith("javascript:"):
                    continue
                checked += 1
                path = urllib.parse.unquote(url.path)
                dest = page_path if not path else os.path.normpath(os.path.join(folder, path))
                if os.path.isdir(dest):
                    dest = os.path.join(dest, "index.html")
                where = "%s: <%s> %s" % (os.path.relpath(page_path, site), tag, target)
                if not dest.startswith(site + os.sep) and dest != site:
                    broken.append(where + " (leaves the site)")
                elif not os.path.isfile(dest):
                    broken.append(where + " (no such file)")
                elif url.fragment and dest.endswith(".html") and \
                        urllib.parse.unquote(url.fragment) not in parse(dest, cache).anchors:
                    broken.append(where + " (no such anchor)")
    for b in broken:
        print("check_links: " + b)
    print("check_links: %d local links and images in %d pages, %d broken" % (checked, len(cache), len(broken)),
          file=sys.stderr)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
