#!/usr/bin/env bash
# Re-split the warp-lang wheel that ../shared/device/stage-wheels.sh staged in .devwheels/p2..p5 into
# parts small enough to travel beside this project's tree: one run takes at most 64 MiB along, and the
# tree (tracked files) has outgrown the ~25 MB that the shared script's four parts leave room for.
# Writes .devwheels/w1..wN (N from the tree's size) and prints the N+1 runs to make, back to back:
#     carry .devwheels/p1   command: mkdir -p /tmp/w && cp .devwheels/p1/* /tmp/w/
#     carry .devwheels/wK   command: cp .devwheels/wK/* /tmp/w/        (K = 1..N-1)
#     carry .devwheels/wN   command: bash .devwheels/wN/install.sh    (the last part and the install)
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
name=$(cat .devwheels/p5/WARP_WHEEL_NAME)
tree_b=$(git ls-files -z | xargs -0 stat -c %s 2>/dev/null | awk '{s += $1} END {print s}')
budget_b=$(( 64 * 1024 * 1024 - tree_b - 2 * 1024 * 1024 ))
[ "$budget_b" -gt $(( 4 * 1024 * 1024 )) ] || { echo "resplit_wheels: the tree ($tree_b bytes) leaves no room under 64 MiB" >&2; exit 1; }
rm -rf .devwheels/w[0-9]* .devwheels/warp.joined
cat .devwheels/p2/warp.part.* .devwheels/p3/warp.part.* .devwheels/p4/warp.part.* .devwheels/p5/warp.part.* > .devwheels/warp.joined
total_b=$(stat -c %s .devwheels/warp.joined)
n=$(( (total_b + budget_b - 1) / budget_b ))
split -n "$n" -d -a 2 .devwheels/warp.joined .devwheels/warp.part.
rm .devwheels/warp.joined
i=1
for part in .devwheels/warp.part.*; do
  mkdir -p ".devwheels/w$i" && mv "$part" ".devwheels/w$i/"
  i=$((i + 1))
done
echo "$name" > ".devwheels/w$n/WARP_WHEEL_NAME"
# The shared install script, reading its parts from the last folder instead of p5.
sed "s#\.devwheels/p5/#.devwheels/w$n/#g" .devwheels/p5/install-wheels.sh > ".devwheels/w$n/install.sh"
echo "tree $tree_b bytes; warp in $n parts of <= $budget_b bytes. Runs, back to back:"
echo "  carry .devwheels/p1   command: mkdir -p /tmp/w && cp .devwheels/p1/* /tmp/w/"
for k in $(seq 1 $((n - 1))); do echo "  carry .devwheels/w$k   command: cp .devwheels/w$k/* /tmp/w/"; done
echo "  carry .devwheels/w$n   command: bash .devwheels/w$n/install.sh"
