#!/usr/bin/env bash
# Static analysis of the firmware-side code: clang-tidy 14 with the checked-in .clang-tidy
# and cppcheck 2.10, over every source of core/, hal/ and firmware/ that a build compiles,
# with the flags that build uses. Prints each finding, then the count per file and tool.
# Exit status: 0 with no finding, 1 with findings, 2 if a tool is missing.
#   tests/static_analysis.sh                    core/ hal/ firmware/
#   tests/static_analysis.sh tests sim_host/plant   any other folders
#
# Sources and flags come from two compile databases, configured here (not built):
#   - the host preset's build/compile_commands.json: core, the host HAL, the loop, the tools;
#   - the cortex-m7 preset's build-m7/compile_commands.json for the sources only the target
#     compiles (board support, the mps2 HAL, benchmark and test images), analysed as
#     --target=arm-none-eabi with newlib's headers.
# A file in both is analysed once, as the host compiles it. Headers are analysed through
# the sources that include them (clang-tidy: HeaderFilterRegex; cppcheck: their folder).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

dirs=("$@")
[ ${#dirs[@]} -gt 0 ] || dirs=(core hal firmware)
for tool in clang-tidy-14 cppcheck; do
  command -v "$tool" >/dev/null || { echo "static_analysis: $tool is missing (toolchains/install-deps.sh)" >&2; exit 2; }
done

cmake --preset host >/dev/null
cmake --preset cortex-m7 >/dev/null
# fc_flash_constants includes a header that a target image generates at build time.
cmake --build --preset cortex-m7 --target constants_dump_header >/dev/null
out=build-static
mkdir -p "$out"
# One database for both tools: the selected folders' sources, host entries first; target
# entries rewritten for clang: the target triple, the cross compiler's own header folders
# (newlib, libstdc++) for that entry's -m flags, GCC-only flags dropped.
/usr/bin/python3 - "$root" "$out/compile_commands.json" "${dirs[@]}" <<'PY'
import json, os, shlex, subprocess, sys
root, target_db, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
gcc_only = ('-fno-tree-loop-distribute-patterns', '-fcallgraph-info', '-fstack-usage')
selected = tuple(f"{root}/{d.strip('/')}/" for d in dirs)
searched = {}

def header_folders(compiler, machine, language):
    """The <...> folders the cross compiler searches, but its own builtin ones (clang has its own)."""
    key = (compiler, tuple(machine), language)
    if key not in searched:
        text = subprocess.run([compiler, '-x', language, *machine, '-E', '-v', '-'], input='',
                              capture_output=True, text=True).stderr.splitlines()
        start = text.index('#include <...> search starts here:') + 1
        end = text.index('End of search list.')
        folders = [os.path.realpath(t.strip()) for t in text[start:end]]
        searched[key] = [f for f in folders if not f.startswith('/usr/lib/gcc/')]
    return searched[key]

entries, seen = [], set()
for db, cross in (('build/compile_commands.json', False), ('build-m7/compile_commands.json', True)):
    for e in json.load(open(f"{root}/{db}")):
        f = e['file']
        if not f.startswith(selected) or f in seen:
            continue
        seen.add(f)
        args = shlex.split(e['command'])
        if cross:
            cxx = args[0].endswith('g++')
            machine = [a for a in args[1:] if a.startswith('-m')]
            folders = header_folders(args[0], machine, 'c++' if cxx else 'c')
            args = ['clang++' if cxx else 'clang', '--target=arm-none-eabi'] + \
                   [x for d in folders for x in ('-isystem', d)] + \
                   [a for a in args[1:] if not a.startswith(gcc_only)]
        entries.append({'directory': e['directory'], 'file': f, 'command': shlex.join(args)})
json.dump(sorted(entries, key=lambda e: e['file']), open(target_db, 'w'), indent=1)
print(f"static_analysis: {len(entries)} sources in {', '.join(dirs)}")
PY
mapfile -t sources < <(/usr/bin/python3 -c "import json,sys; [print(e['file']) for e in json.load(open(sys.argv[1]))]" "$out/compile_commands.json")

header_regex="^${root}/($(IFS='|'; echo "${dirs[*]}"))/"
echo "=== clang-tidy ($(clang-tidy-14 --version | grep -o 'version [0-9.]*'))"
# One clang-tidy per source, as many at a time as there are cores (each takes tens of
# seconds through Eigen's templates); their findings are merged and sorted afterwards.
mkdir -p "$out/clang-tidy.d"
rm -f "$out/clang-tidy.d/"*.txt
finding_regex="^${root}/($(IFS='|'; echo "${dirs[*]}"))/.*: (warning|error): "
export out header_regex finding_regex
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc 2>/dev/null || echo 2)" -I{} sh -c \
  'clang-tidy-14 -p "$out" --quiet --header-filter="$header_regex" "$1" 2>/dev/null \
     | grep -E "$finding_regex" > "$out/clang-tidy.d/$(echo "$1" | tr / _).txt" || true' sh {}
cat "$out/clang-tidy.d/"*.txt > "$out/clang-tidy.txt" 2>/dev/null || : > "$out/clang-tidy.txt"
sort -u -o "$out/clang-tidy.txt" "$out/clang-tidy.txt"   # a header's finding, once

echo "=== cppcheck ($(cppcheck --version))"
cppcheck --project="$out/compile_commands.json" --enable=warning,style,performance,portability \
         --inline-suppr --suppress=missingIncludeSystem --suppress='*:/usr/*' -q -j2 \
         --template='{file}:{line}:{column}: {severity}: {message} [{id}]' 2> "$out/cppcheck.raw" >/dev/null || true
# cppcheck names files relative to the database's folder or absolutely: one form, ours only.
# One finding per place and check: cppcheck repeats a template's finding per instantiation.
sed "s|^${root}/||" "$out/cppcheck.raw" | grep -E "^($(IFS='|'; echo "${dirs[*]}"))/" | sort -u \
  | awk '{ key = $1 " " $NF } !seen[key]++' | sed "s|^|${root}/|" > "$out/cppcheck.txt" || true

status=0
for tool in clang-tidy cppcheck; do
  n=$(wc -l < "$out/$tool.txt")
  echo "--- $tool: $n finding(s)"
  if [ "$n" -gt 0 ]; then
    status=1
    sed "s|^${root}/||" "$out/$tool.txt"
    echo "--- $tool per file"
    sed -E "s|^${root}/||; s|:[0-9]+:[0-9]+: .*||" "$out/$tool.txt" | sort | uniq -c | sort -rn
  fi
done
[ $status -eq 0 ] && echo "static_analysis: no findings in ${dirs[*]}"
exit $status
