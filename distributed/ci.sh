#!/usr/bin/env bash
# CI for distributed/ (its own workspace, needing MPI): installs the Debian packages, builds,
# lints and tests the package, then runs its bit-identity check under mpirun with 1, 2 and 4
# ranks. Exits nonzero if anything fails, except that when the packages cannot be installed
# it says so in one line and exits 0 (skipping only this step). Called from .ci/run as
# `bash distributed/ci.sh`; runs from any directory.
set -uo pipefail
cd "$(dirname "$0")"

# Everything the build needs beyond Rust: Open MPI's headers and library, its mpirun,
# libclang for mpi-sys's bindgen, pkg-config to find MPI.
packages=(libopenmpi-dev openmpi-bin libclang-dev pkg-config)
if ! dpkg -s "${packages[@]}" >/dev/null 2>&1 || ! command -v mpirun >/dev/null; then
    log=$(mktemp)
    if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
        --no-install-recommends "${packages[@]}"; } >"$log" 2>&1; then
        echo "distributed: SKIPPED, could not install ${packages[*]} (apt-get failed: $(tail -n 1 "$log"))"
        exit 0
    fi
fi

set -e
target_dir=${CARGO_TARGET_DIR:-$PWD/target}
# CI runs as root, which mpirun refuses unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "distributed: cargo fmt --check"
cargo fmt --check
echo "distributed: cargo clippy --release --all-targets -- -D warnings"
cargo clippy --locked --release --all-targets -- -D warnings
echo "distributed: cargo build --release"
cargo build --locked --release
echo "distributed: cargo test --release (partition, simulated ranks, command line)"
cargo test --locked --release
binary=$target_dir/release/mc-distributed
for ranks in 1 2 4; do
    echo "distributed: mpirun -n $ranks mc-distributed --check"
    # --oversubscribe: 4 ranks on a 2-core machine (and 2 where fewer slots are reported).
    mpirun --oversubscribe -n "$ranks" "$binary" --check
done
echo "distributed: bit-identical for 1, 2 and 4 ranks"
