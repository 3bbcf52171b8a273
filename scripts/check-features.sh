#!/usr/bin/env bash
# The release builds that run-tests.sh makes in target/release (fmu-build,
# the command, `cargo test --workspace`) must resolve every shared dependency
# with the same features: where one differs, cargo compiles it, and everything
# above it (nalgebra, every workspace crate), once more. Fails naming the
# dependencies whose features differ.
set -euo pipefail
cd "$(dirname "$0")/.."
features() {
    cargo tree --locked -q "$@" -f '{p}|{f}' --prefix none | sed 's/ (\*)$//; s/ (proc-macro)$//' | sort -u
}
workspace=$(features --workspace)
status=0
for build in "-p fmu-build" "-p tank-impedance"; do
    # shellcheck disable=SC2086 # the two words of the package selection
    own=$(features $build -e normal,build)
    # a package of both graphs whose features are not the workspace's
    differ=$(comm -23 <(echo "$own") <(echo "$workspace") | cut -d'|' -f1 |
        while read -r pkg; do
            if echo "$workspace" | grep -qF "$pkg|"; then echo "$pkg"; fi
        done)
    if [ -n "$differ" ]; then
        echo "check-features: \`cargo build $build\` and \`cargo test --workspace\` resolve these with other features:" >&2
        while read -r pkg; do
            echo "  $(echo "$own" | grep -F "$pkg|")   (workspace: $(echo "$workspace" | grep -F "$pkg|" | cut -d'|' -f2))" >&2
        done <<<"$differ"
        status=1
    fi
done
[ "$status" = 0 ] && echo "check-features: the release builds share every dependency"
exit "$status"
