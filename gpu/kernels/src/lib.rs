//! GPU kernels running montecarlo's samplers, one index per thread, built to PTX for
//! `nvptx64-nvidia-cuda` (see `../build-ptx.sh`).
//!
//! Thread `i = blockIdx.x·blockDim.x + threadIdx.x` computes item `i < count` with the
//! function of `mc_gpu_shared` named in each kernel's doc, and writes it to its own slot of the
//! output buffer. The host runner calls the same functions for its CPU reference.
//!
//! | entry point | output per index | shared function |
//! |---|---|---|
//! | `sobol_points` | 2 × f32 | `sobol_point` |
//! | `exponential_samples` | f32 | `exponential_sample` |
//! | `table_samples` | f32 | `table_sample` |
//! | `cosine_directions` | 3 × f32 | `cosine_direction` |
//! | `cone_directions` | 3 × f32 | `cone_direction` |
//! | `lighting_terms` | f64 term, and one f64 sum per block | `lighting_term`, `block_sum` |
//!
//! Invalid parameters (a rate the exponential refuses, a CDF that is not one) make every
//! output NaN rather than trapping, so the host sees them; the runner validates them first.
//!
//! This is the one crate of the package with `unsafe`: a kernel receives raw device pointers
//! and reads the thread index through `core::arch::nvptx` intrinsics, which are `unsafe fn`s.
//! Each use says why it is sound.
#![no_std]
#![cfg_attr(target_arch = "nvptx64", feature(abi_ptx, stdarch_nvptx))]

#[cfg(target_arch = "nvptx64")]
mod device {
    use core::arch::nvptx;

    use mc_gpu_shared::{Exponential, OwenSobol, TableCdf, UniformCone};

    /// A kernel that fails an internal bounds check (a bug, not a caller error) stops the whole
    /// launch: the host then gets `CUDA_ERROR_LAUNCH_FAILED` instead of wrong numbers.
    #[panic_handler]
    fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
        // SAFETY: `trap` aborts the kernel; it has no precondition.
        unsafe { nvptx::trap() }
    }

    /// This thread's global index in a one-dimensional launch.
    #[inline(always)]
    fn thread_index() -> u64 {
        // SAFETY: the special registers %ctaid.x, %ntid.x and %tid.x are readable by every
        // thread of every kernel; reading them has no side effect.
        let (block, size, thread) = unsafe {
            (
                nvptx::_block_idx_x(),
                nvptx::_block_dim_x(),
                nvptx::_thread_idx_x(),
            )
        };
        u64::from(block) * u64::from(size) + u64::from(thread)
    }

    /// Writes `values` to `out[index·N .. index·N + N]`.
    ///
    /// # Safety
    /// `out` points to a device buffer of at least `count·N` elements of `T`, and `index < count`.
    /// The launch gives each thread a distinct `index`, so no two threads write the same
    /// element, and no thread reads the buffer: there is no data race.
    #[inline(always)]
    unsafe fn write<T: Copy, const N: usize>(out: *mut T, index: u64, values: [T; N]) {
        for (lane, value) in values.into_iter().enumerate() {
            // SAFETY: index·N + lane < count·N, inside the buffer (the caller's contract).
            unsafe { out.add(index as usize * N + lane).write(value) };
        }
    }

    /// `out[2i], out[2i+1]` = dimensions 0, 1 of Owen-scrambled Sobol point `i` (`sobol_point`).
    ///
    /// # Safety
    /// `out` holds at least `2·count` f32 on the device.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn sobol_points(seed: u64, count: u32, out: *mut f32) {
        let index = thread_index();
        if index < u64::from(count) {
            let points = OwenSobol::new(seed);
            let value = mc_gpu_shared::sobol_point(&points, index as u32);
            // SAFETY: index < count and `out` holds 2·count f32 (this kernel's contract).
            unsafe { write(out, index, value) };
        }
    }

    /// `out[i]` = an exponential sample of rate `rate` (`exponential_sample`); NaN everywhere if
    /// `Exponential::new(rate)` refuses the rate.
    ///
    /// # Safety
    /// `out` holds at least `count` f32 on the device.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn exponential_samples(
        rate: f32,
        seed: u64,
        count: u32,
        out: *mut f32,
    ) {
        let index = thread_index();
        if index < u64::from(count) {
            let points = OwenSobol::new(seed);
            let value = match Exponential::new(rate) {
                Ok(exponential) => {
                    mc_gpu_shared::exponential_sample(&exponential, &points, index as u32)
                }
                Err(_) => f32::NAN,
            };
            // SAFETY: index < count and `out` holds count f32 (this kernel's contract).
            unsafe { write(out, index, [value]) };
        }
    }

    /// `out[i]` = a sample of the piecewise-constant density on `[min, max]` whose CDF is
    /// `cdf[0..cdf_len]` (`table_sample`); NaN everywhere if `TableCdf::new` refuses it.
    ///
    /// # Safety
    /// `cdf` holds at least `cdf_len` f64 on the device, not written during the launch; `out`
    /// holds at least `count` f32.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn table_samples(
        cdf: *const f64,
        cdf_len: u32,
        min: f32,
        max: f32,
        seed: u64,
        count: u32,
        out: *mut f32,
    ) {
        let index = thread_index();
        if index < u64::from(count) {
            // SAFETY: `cdf` points to `cdf_len` initialized f64 that nothing writes while the
            // kernel runs (this kernel's contract), so a shared slice over them is valid for
            // the whole kernel; every thread only reads it.
            let cdf = unsafe { core::slice::from_raw_parts(cdf, cdf_len as usize) };
            let points = OwenSobol::new(seed);
            let value = match TableCdf::new(cdf, min, max) {
                Ok(table) => mc_gpu_shared::table_sample(&table, &points, index as u32),
                Err(_) => f32::NAN,
            };
            // SAFETY: index < count and `out` holds count f32 (this kernel's contract).
            unsafe { write(out, index, [value]) };
        }
    }

    /// `out[3i .. 3i+3]` = a cosine-weighted hemisphere direction (`cosine_direction`).
    ///
    /// # Safety
    /// `out` holds at least `3·count` f32 on the device.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn cosine_directions(seed: u64, count: u32, out: *mut f32) {
        let index = thread_index();
        if index < u64::from(count) {
            let points = OwenSobol::new(seed);
            let value = mc_gpu_shared::cosine_direction(&points, index as u32);
            // SAFETY: index < count and `out` holds 3·count f32 (this kernel's contract).
            unsafe { write(out, index, value) };
        }
    }

    /// `out[3i .. 3i+3]` = a uniform direction in the cone `cos θ ≥ cos_theta_max`
    /// (`cone_direction`); NaN everywhere if `UniformCone::new` refuses the cone.
    ///
    /// # Safety
    /// `out` holds at least `3·count` f32 on the device.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn cone_directions(
        cos_theta_max: f32,
        seed: u64,
        count: u32,
        out: *mut f32,
    ) {
        let index = thread_index();
        if index < u64::from(count) {
            let points = OwenSobol::new(seed);
            let value = match UniformCone::new(cos_theta_max) {
                Ok(cone) => mc_gpu_shared::cone_direction(&cone, &points, index as u32),
                Err(_) => [f32::NAN; 3],
            };
            // SAFETY: index < count and `out` holds 3·count f32 (this kernel's contract).
            unsafe { write(out, index, value) };
        }
    }

    /// `terms[i]` = direct-lighting term `i` (`lighting_term`); then thread 0 of block `b` writes
    /// `block_sums[b]` = the sum of its block's terms in index order (`block_sum`).
    ///
    /// # Safety
    /// `terms` holds at least `count` f64 and `block_sums` at least `gridDim.x` f64 on the
    /// device; the launch is one-dimensional.
    #[unsafe(no_mangle)]
    pub unsafe extern "ptx-kernel" fn lighting_terms(
        seed: u64,
        count: u32,
        terms: *mut f64,
        block_sums: *mut f64,
    ) {
        let index = thread_index();
        if index < u64::from(count) {
            let points = OwenSobol::new(seed);
            let term = mc_gpu_shared::lighting_term(&points, index as u32);
            // SAFETY: index < count and `terms` holds count f64 (this kernel's contract).
            unsafe { write(terms, index, [term]) };
        }
        // Every thread of the block reaches this barrier (no early return above), as
        // `bar.sync` requires.
        // SAFETY: called unconditionally by all threads of the block. The barrier also orders
        // memory: the block's writes to `terms` above are visible to every thread of the
        // block after it.
        unsafe { nvptx::_syncthreads() };
        // SAFETY: reading the special registers %tid.x, %ctaid.x, %ntid.x has no precondition.
        let (thread, block, size) = unsafe {
            (
                nvptx::_thread_idx_x(),
                nvptx::_block_idx_x(),
                nvptx::_block_dim_x(),
            )
        };
        let first = u64::from(block) * u64::from(size);
        if thread == 0 && first < u64::from(count) {
            let end = (first + u64::from(size)).min(u64::from(count));
            let len = (end - first) as usize;
            // SAFETY: terms[first .. end] lie inside the `count` f64 of `terms`, were written
            // by this block's threads before the barrier (so they are initialized and visible),
            // and no thread writes them after it: a shared slice over them is valid here.
            let block_terms =
                unsafe { core::slice::from_raw_parts(terms.add(first as usize), len) };
            let sum = mc_gpu_shared::block_sum(block_terms);
            // SAFETY: block < gridDim.x and `block_sums` holds gridDim.x f64; only thread 0 of
            // this block writes slot `block`.
            unsafe { write(block_sums, u64::from(block), [sum]) };
        }
    }
}
