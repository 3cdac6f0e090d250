#!/bin/sh
# README.md's integration examples are lines of code the tests build and run, so the README
# shows code that works: samples/hello_text/main.cpp's lines between "// readme: begin" and
# "// readme: end" (HelloText.DrawsTheHudTextAndTheLabel runs it), and those of a test between
# "// readme NAME: begin" and "// readme NAME: end", two spaces of indentation less.
# Arguments: README.md, the source, and NAME (default hello_text: the README block between
# "<!-- NAME: begin" and "<!-- NAME: end -->"). Prints the difference and exits 1 when they differ.
readme=$1 sample=$2 name=${3:-hello_text}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
if [ "$name" = hello_text ]; then marker="readme"; else marker="readme $name"; fi
sed -n "/^ *\/\/ $marker: begin\$/,/^ *\/\/ $marker: end\$/p" "$sample" | sed '1d;$d' | sed 's/^  //' >"$tmp/sample"
# The README's block: the marker line, ```cpp, the code, ```, the end marker.
sed -n "/^<!-- $name: begin/,/^<!-- $name: end -->\$/p" "$readme" | sed '1,2d' | sed '$d' | sed '$d' >"$tmp/readme"
if [ ! -s "$tmp/sample" ] || [ ! -s "$tmp/readme" ]; then
  echo "check_readme_snippet: no snippet found (markers missing in $sample or $readme)" >&2
  exit 1
fi
if ! diff -u "$tmp/sample" "$tmp/readme" >"$tmp/diff"; then
  echo "check_readme_snippet: README.md's example differs from $sample (copy the sample's lines):" >&2
  cat "$tmp/diff" >&2
  exit 1
fi
