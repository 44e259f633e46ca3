#!/usr/bin/env bash
# Builds the documentation site into build/site/ (open build/site/index.html), with mkdocs in
# strict mode: a link to a missing page or file fails, and so does a page of docs/ missing
# from mkdocs.yml's nav. The home page is README.md; its links into docs/ are rewritten to
# the site's, and the pages' links to the README to the home page. The API reference
# (Doxygen, `cmake --build build --target docs`, which this script runs) is copied in as api/.
# Needs the host build tree in build/ (cmake --preset host).
set -euo pipefail
cd "$(dirname "$0")/.."
stage=build/site-src
[ -f build/CMakeCache.txt ] || { echo "build-site.sh: no build/ (run cmake --preset host first)" >&2; exit 1; }
cmake --build build --target docs >/dev/null
rm -rf "$stage" build/site
mkdir -p "$stage"
cp docs/*.md "$stage/"
cp -r docs/figures "$stage/figures"
sed 's#](docs/#](#g' README.md > "$stage/index.md"
sed -i 's#](\.\./README\.md#](index.md#g' "$stage"/*.md
cp -r build/docs/html "$stage/api"
log=$(mkdocs build 2>&1) || { printf '%s\n' "$log" >&2; exit 1; }
if printf '%s\n' "$log" | grep -q 'not included in the "nav"'; then
  printf '%s\n' "$log" >&2
  echo "build-site.sh: a page of docs/ is missing from the nav of mkdocs.yml" >&2
  exit 1
fi
echo "build-site.sh: built build/site/index.html"
