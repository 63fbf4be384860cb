#!/usr/bin/env bash
# Builds the kernels to PTX: `<target dir>/nvptx64-nvidia-cuda/release/mc_gpu_kernels.ptx`.
# Needs no GPU and no CUDA toolkit: rustc's NVPTX backend writes the PTX, rust-src provides
# `core` (-Zbuild-std; the prebuilt rust-std for the target is not used), and the
# llvm-bitcode-linker component links the crates into one module.
#
#   PTX_ARCH   the PTX target, default sm_75 (Turing and later: every GPU CUDA 12 and 13
#              drivers support; use sm_61 for Pascal, sm_52 for Maxwell with a CUDA 12 driver).
#   CARGO_TARGET_DIR   as usual (default gpu/target).
#
# RUSTC_BOOTSTRAP=1 lets the stable toolchain accept -Zbuild-std and the kernels'
# `abi_ptx`/`stdarch_nvptx` features; nothing else is unstable.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
arch="${PTX_ARCH:-sm_75}"
target_dir="${CARGO_TARGET_DIR:-$here/target}"
RUSTC_BOOTSTRAP=1 RUSTFLAGS="-C target-cpu=$arch" \
  cargo build --manifest-path "$here/Cargo.toml" --release --locked \
  -Zbuild-std=core --target nvptx64-nvidia-cuda -p mc-gpu-kernels --target-dir "$target_dir"
ptx="$target_dir/nvptx64-nvidia-cuda/release/mc_gpu_kernels.ptx"
test -s "$ptx"
echo "$ptx"
