# Sourced by the benchmark scripts right after `set -euo pipefail`, with the script's arguments:
#   source "$(dirname "$0")/../common/script_help.sh" "$@"
# On --help or -h it prints the script's leading comment block (its usage) and exits 0.
for arg in "$@"; do
    if [[ $arg == --help || $arg == -h ]]; then
        awk 'NR == 1 && /^#!/ { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
        exit 0
    fi
done
