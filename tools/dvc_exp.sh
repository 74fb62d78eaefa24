# Sourced by the tools that run DVC experiments in this workspace (ablation.sh, students_seeds.sh).
# `dvc exp run` checks out a detached HEAD while an experiment runs and leaves the last experiment's
# params, lock and outputs in the workspace; these two functions guard and undo that.

# exp_begin TOOL RECORD...: refuse uncommitted changes outside the RECORD paths (the tool's own output)
# and a detached HEAD; on exit, put the branch back if a stopped experiment left HEAD detached.
exp_begin() {
  local tool=$1
  shift
  git diff --quiet HEAD -- . "${@/#/:(exclude)}" || {
    echo "$tool: the workspace has uncommitted changes (commit or stash them first)" >&2; exit 2; }
  exp_branch=$(git symbolic-ref -q --short HEAD) || { echo "$tool: HEAD is detached (check out a branch first)" >&2; exit 2; }
  trap '[ "$(git symbolic-ref -q --short HEAD)" = "$exp_branch" ] || git checkout -q "$exp_branch"' EXIT
}

# exp_end RECORD...: every tracked file but the RECORD paths back to the commit, and DVC's outputs with them.
exp_end() {
  git checkout -- . "${@/#/:(exclude)}"
  dvc checkout -q
}
