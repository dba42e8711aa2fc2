# report.sh: sourced by the shell tests after setting `name`: counts the
# checks and prints them the same way ("NAME: ok: ...", "NAME: FAIL: ...",
# then "N passed, N failed[, N skipped]" from report_end).
pass=0
fail=0
skip=0
ok() { echo "$name: ok: $1"; pass=$((pass + 1)); }
bad() { echo "$name: FAIL: $1"; fail=$((fail + 1)); }
skipped() { echo "$name: skipped: $1"; skip=$((skip + 1)); }
report_end() {
    if [ "$skip" -gt 0 ]; then echo "$pass passed, $fail failed, $skip skipped"
    else echo "$pass passed, $fail failed"; fi
    [ "$fail" -eq 0 ]
}
