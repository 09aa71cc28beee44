# Sourced by the script tests: `fresh_work_dir NAME DIR` clears and makes the work folder (refusing
# /, the repository and $HOME) and sets `work` to its absolute path; `check DESCRIPTION COMMAND...`
# prints ok or FAIL and counts into `passed` and `failed`. The caller sets `root`.
passed=0 failed=0
fresh_work_dir() {
  case $(realpath -m "$2") in / | "$root" | "$HOME") echo "$1: refusing to clear $2" >&2; exit 2 ;; esac
  rm -rf "$2"
  mkdir -p "$2"
  work=$(realpath "$2")
}
check() {
  local what=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
    echo "ok:   $what"
  else
    failed=$((failed + 1))
    echo "FAIL: $what"
  fi
}
