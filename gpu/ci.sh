#!/usr/bin/env bash
# CI for gpu/ (its own workspace): builds the kernels to PTX (no GPU needed), checks the PTX,
# lints and tests the host crates, and runs the runner, which compares GPU and CPU where a
# CUDA driver is present and otherwise says so in one line and exits 0.
#
# Needs the rust-src, llvm-tools and llvm-bitcode-linker components (added here; if they cannot
# be downloaded, it says so in one line and exits 0). NVIDIA's ptxas is optional: taken from
# PyPI's nvidia-cuda-nvcc-cu12 wheel when pip can get it, to check that the PTX assembles.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$here/target}"
start=$(date +%s)
step() { printf '\n== gpu: %s (%ss)\n' "$1" "$(( $(date +%s) - start ))"; }

step "toolchain"
if ! rustup component add rust-src llvm-tools llvm-bitcode-linker >/dev/null 2>&1; then
  echo "gpu: could not add rust-src/llvm-tools/llvm-bitcode-linker (no download?): skipping the GPU checks"
  exit 0
fi
rustup component add rustfmt clippy >/dev/null 2>&1 || true

step "PTX (build-ptx.sh)"
ptx="$(./build-ptx.sh | tail -n 1)"
ls -l "$ptx"
grep -E '^\.(version|target) ' "$ptx"

step "every kernel's entry point is in the PTX"
for entry in sobol_points exponential_samples table_samples cosine_directions cone_directions lighting_terms; do
  if ! grep -qE "^\.visible \.entry ${entry}\(" "$ptx"; then
    echo "gpu: no '.entry ${entry}' in $ptx" >&2
    exit 1
  fi
  echo ".entry $entry"
done

step "the PTX's signatures and arithmetic (mc-gpu-runner --check-ptx)"
cargo run --locked --quiet -p mc-gpu-runner -- --check-ptx --ptx "$ptx"

step "ptxas (optional, from PyPI)"
venv="$CARGO_TARGET_DIR/ptxas-venv"
if [ ! -x "$venv/bin/pip" ]; then
  python3 -m venv "$venv" >/dev/null 2>&1 || true
fi
if [ -x "$venv/bin/pip" ] && "$venv/bin/pip" install --quiet --disable-pip-version-check "nvidia-cuda-nvcc-cu12==12.9.86" >/dev/null 2>&1; then
  ptxas="$(find "$venv" -type f -name ptxas | head -n 1)"
  for arch in sm_75 sm_86 sm_90; do
    "$ptxas" -arch="$arch" -O3 "$ptx" -o "$CARGO_TARGET_DIR/mc_gpu_kernels.$arch.cubin"
    echo "ptxas $("$ptxas" --version | tail -n 1 | awk '{print $NF}'): assembles for $arch"
  done
else
  echo "gpu: ptxas not available (pip could not install nvidia-cuda-nvcc-cu12): skipping the assembly check"
fi

step "cargo fmt --check"
# -p, not --all: --all would also check (and `cargo fmt --all` rewrite) ../crates, the path
# dependencies, which the root workspace's CI checks.
cargo fmt -p mc-gpu-shared -p mc-gpu-kernels -p mc-gpu-runner --check

step "cargo clippy (host crates)"
cargo clippy --locked -p mc-gpu-shared -p mc-gpu-runner --all-targets -- -D warnings

step "cargo clippy (kernel crate, nvptx64)"
RUSTC_BOOTSTRAP=1 cargo clippy --locked --release -Zbuild-std=core --target nvptx64-nvidia-cuda \
  -p mc-gpu-kernels -- -D warnings

step "cargo doc"
RUSTDOCFLAGS="-D warnings" cargo doc --locked --no-deps -p mc-gpu-shared -p mc-gpu-runner

step "cargo test (host crates, no GPU needed)"
MC_GPU_PTX="$ptx" cargo test --locked

step "the runner (skips without a CUDA driver)"
cargo run --locked --release --quiet -p mc-gpu-runner -- --ptx "$ptx"

step "done"
