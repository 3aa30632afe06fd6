#!/usr/bin/env bash
# The docs test: every command in a ```sh (or ```bash) block of every README.md in the tree is
# run as written and must exit 0, or its block is marked, on the line before the block, with
#   <!-- docs test: not run: REASON -->
# and is listed as skipped with that reason. The commands run from the source root with the
# build tree's programs on PATH (<build>/bin, as README.md tells users), HOME in a temporary
# folder (so "~/vtt" is the test's own), and DDS on loopback in a domain of the test's own.
#   tests/docs/docs_test.sh SOURCE_DIR BUILD_DIR [--list]   (--list: print, run nothing)
set -uo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
list_only=0
[ "${3:-}" = "--list" ] && list_only=1
cd "$source_dir"

# file, line, reason (or empty), command: one record per command (continuations joined),
# fields separated by the unit separator (\037; a tab would merge an empty reason away).
extract() {
  find . -name README.md -not -path './build/*' -not -path './.git/*' \
    -not -path '*/node_modules/*' | sort | while read -r file; do
    awk -v file="${file#./}" '
      function flush() { if (cmd != "") printf "%s\037%d\037%s\037%s\n", file, cmd_line, reason, cmd; cmd = "" }
      /^```/ {
        if (in_block) { flush(); in_block = 0; next }
        lang = substr($0, 4)
        if (lang == "sh" || lang == "bash") {
          in_block = 1
          reason = ""
          if (match(previous, /<!-- docs test: not run: .* -->/)) {
            reason = substr(previous, RSTART + 25, RLENGTH - 29)
          }
        } else {
          in_fence = !in_fence
        }
        next
      }
      in_block {
        line = $0
        sub(/^[ \t]+/, "", line)
        if (cmd == "" && (line == "" || line ~ /^#/)) next
        if (cmd == "") cmd_line = NR
        if (line ~ /\\$/) { cmd = cmd substr(line, 1, length(line) - 1) " "; next }
        cmd = cmd line
        flush()
        next
      }
      NF { previous = $0 }
    ' "$file"
  done
}

home=$(mktemp -d /tmp/vtt_docs_home.XXXXXX)
trap 'rm -rf "$home"' EXIT
export HOME="$home"
export PATH="$build_dir/bin:$PATH"
export ROS_DOMAIN_ID="${VTT_DOCS_TEST_DOMAIN:-131}"
export VTT_DDS_CONFIG="$source_dir/config/dds/loopback.{vendor}.xml"

ran=0
skipped=0
failed=0
while IFS=$'\037' read -r file line reason cmd; do
  if [ -n "$reason" ]; then
    echo "SKIP $file:$line: $cmd  (not run: $reason)"
    skipped=$((skipped + 1))
    continue
  fi
  if [ "$list_only" -eq 1 ]; then
    echo "RUN  $file:$line: $cmd"
    continue
  fi
  started=$SECONDS
  output=$(timeout 300 bash -c "$cmd" 2>&1 </dev/null)
  status=$?
  ran=$((ran + 1))
  if [ "$status" -eq 0 ]; then
    echo "OK   $file:$line: $cmd  ($((SECONDS - started)) s)"
  else
    failed=$((failed + 1))
    echo "FAIL $file:$line: $cmd  (exit status $status after $((SECONDS - started)) s); its output ends:"
    printf '%s\n' "$output" | tail -n 25 | sed 's/^/     | /'
  fi
done < <(extract)
echo "docs test: $ran commands run, $failed failed, $skipped skipped (marked not runnable)"
[ "$list_only" -eq 1 ] || [ "$ran" -gt 0 ] || { echo "no command found: the extraction is broken"; exit 1; }
[ "$failed" -eq 0 ]
