#!/bin/sh
# citations.sh: every document the sources cite is in the repository, and
# every section they cite exists. A citation is "doc/NAME.md §N" (also
# "§N and §M", "§N to §M", "§N, §M"), optionally followed by a quoted
# heading ("doc/pipeline.md §2 \"Defaults\""), which must be a heading of
# that page. The names the workbench's specification went by (its files in
# a spec folder, and "FF" with a section sign) must not appear: a clone
# does not have that folder.
# Also every relative link of README.md and doc/*.md leads to a file.
set -u
name=citations
. "$(dirname "$0")/report.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git ls-files src include tests Makefile scripts examples 2>/dev/null | grep -v '^tests/fuzz/corpus/' |
    grep -E '\.(c|h|cpp|sh)$|^Makefile$|^scripts/' > "$tmp/files" ||
    find src include tests scripts examples Makefile -type f ! -path 'tests/fuzz/corpus/*' > "$tmp/files"

# The workbench's names.
if xargs grep -nE 'FF §[0-9]|spec/(fixed-function|render-contract)|render-contract (§|section)|fixed-function\.md' < "$tmp/files" > "$tmp/old"; then
    bad "citations of the workbench, which a clone does not have: $(head -n 3 "$tmp/old" | tr '\n' ' ')"
else
    ok "no citation of the workbench's spec"
fi

# Every doc/ file named.
n=0
for f in $(xargs grep -ohE 'doc/[A-Za-z0-9_.-]+\.(md|1)' < "$tmp/files" | sort -u); do
    case $f in doc/[A-Z]*.*) continue ;; esac     # a placeholder (doc/PROGRAM.1)
    n=$((n + 1))
    [ -f "$f" ] || bad "$f is cited but not in the repository ($(xargs grep -lF "$f" < "$tmp/files" | head -n 2 | tr '\n' ' '))"
done
ok "$n documents cited, each present"

# Every section cited: "doc/X.md §N ..." with the numbers that follow it.
xargs grep -ohE 'doc/[A-Za-z0-9_-]+\.md( §[0-9]+((,| and| to| or) §[0-9]+)*)( "[^"]+")?' < "$tmp/files" |
    grep '§' | sort -u > "$tmp/sections"
count=0
while IFS= read -r cite; do
    doc=${cite%% *}
    [ -f "$doc" ] || continue
    rest=${cite#* }
    title=$(echo "$rest" | sed -n 's/.*"\(.*\)".*/\1/p')
    for num in $(echo "$rest" | sed 's/"[^"]*"//' | grep -oE '§[0-9]+' | tr -d '§'); do
        count=$((count + 1))
        grep -qE "^## $num\. " "$doc" || bad "$cite: $doc has no section $num"
    done
    if [ -n "$title" ]; then
        count=$((count + 1))
        grep -qE "^#+ .*$title" "$doc" || bad "$cite: $doc has no heading \"$title\""
    fi
done < "$tmp/sections"
ok "$count section and heading citations, each found"

# Relative links of the README and doc/*.md.
links=0
for md in README.md doc/*.md; do
    dir=$(dirname "$md")
    for target in $(grep -oE '\]\([^)#: ]+\)' "$md" | sed 's/^](//; s/)$//'); do
        links=$((links + 1))
        [ -e "$dir/$target" ] || bad "$md links to $target, which is not there"
    done
done
ok "$links relative links in README.md and doc/, each leading to a file"
report_end
