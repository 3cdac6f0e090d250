#!/bin/sh
# README.md's integration example is samples/hello_text/main.cpp's lines between
# "// readme: begin" and "// readme: end", two spaces of indentation less: the sample is
# built and run by the tests (HelloText.DrawsTheHudTextAndTheLabel), so the README shows code that works.
# Arguments: README.md, the sample. Prints the difference and exits 1 when they differ.
readme=$1 sample=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
sed -n '/^ *\/\/ readme: begin$/,/^ *\/\/ readme: end$/p' "$sample" | sed '1d;$d' | sed 's/^  //' >"$tmp/sample"
# The README's block: the marker line, ```cpp, the code, ```, the end marker.
sed -n '/^<!-- hello_text: begin/,/^<!-- hello_text: end -->$/p' "$readme" | sed '1,2d' | sed '$d' | sed '$d' >"$tmp/readme"
if [ ! -s "$tmp/sample" ] || [ ! -s "$tmp/readme" ]; then
  echo "check_readme_snippet: no snippet found (markers missing in $sample or $readme)" >&2
  exit 1
fi
if ! diff -u "$tmp/sample" "$tmp/readme" >"$tmp/diff"; then
  echo "check_readme_snippet: README.md's example differs from $sample (copy the sample's lines):" >&2
  cat "$tmp/diff" >&2
  exit 1
fi
