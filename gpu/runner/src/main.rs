//! `mc-gpu-runner [--ptx PATH] [--count N]`: launches every kernel of the PTX module on GPU 0,
//! copies the results back, and compares them with the CPU reference on the same indices.
//!
//! Prints one line per kernel: samples per second on the GPU and on one CPU core, and the
//! largest CPU/GPU difference in ulps against the kernel's bound (0 for every kernel: see
//! `Kernel::ulp_bound`). Exits 1 if a kernel exceeds its bound, 2 on a usage or CUDA error, and
//! 0 after one line saying so when there is no CUDA driver or no usable device: a machine
//! without a GPU never fails.
//!
//! The PTX comes from `build-ptx.sh`; by default the runner reads
//! `$CARGO_TARGET_DIR/nvptx64-nvidia-cuda/release/mc_gpu_kernels.ptx` (`gpu/target/…` when the
//! variable is unset), or the path in `MC_GPU_PTX`, or `--ptx`.
//!
//! `unsafe` is denied here except in two functions: checking that libcuda can be loaded, and
//! launching a kernel (cudarc cannot check a kernel's argument list against its PTX signature,
//! so a launch is `unsafe`); each says why it is sound.
#![deny(unsafe_code)]

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::{Duration, Instant};

use cudarc::driver::{
    CudaContext, CudaModule, CudaStream, DriverError, LaunchArgs, LaunchConfig, PushKernelArg,
};
use cudarc::nvrtc::Ptx;
use mc_gpu_runner::{Kernel, Output, Parameters, Samplers, reference_of};
use mc_gpu_shared::{BLOCK_SIZE, SKY_IRRADIANCE};

/// The default number of indices per kernel.
const DEFAULT_COUNT: u32 = 1 << 22;

struct Arguments {
    ptx: PathBuf,
    count: u32,
    /// `--check-ptx`: check the PTX (entry points, signatures, no fusable arithmetic) and stop.
    check_only: bool,
}

fn default_ptx() -> PathBuf {
    if let Some(path) = std::env::var_os("MC_GPU_PTX") {
        return PathBuf::from(path);
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"));
    target.join("nvptx64-nvidia-cuda/release/mc_gpu_kernels.ptx")
}

fn parse_arguments() -> Result<Arguments, String> {
    let mut arguments = Arguments {
        ptx: default_ptx(),
        count: DEFAULT_COUNT,
        check_only: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--ptx" => {
                arguments.ptx = PathBuf::from(args.next().ok_or("--ptx needs a path")?);
            }
            "--count" => {
                let value = args.next().ok_or("--count needs a number")?;
                arguments.count = match value.parse::<u32>() {
                    Ok(count) if count >= 1 => count,
                    _ => return Err(format!("--count {value}: must be an integer in 1..=2³²−1")),
                };
            }
            "--check-ptx" => arguments.check_only = true,
            "--help" | "-h" => {
                return Err(
                    "usage: mc-gpu-runner [--ptx PATH] [--count N] [--check-ptx]".to_string(),
                );
            }
            other => return Err(format!("unknown argument {other:?} (try --help)")),
        }
    }
    Ok(arguments)
}

/// Whether the CUDA driver library can be loaded. cudarc's dynamic loading panics at the first
/// driver call when it cannot, so the runner asks first.
#[allow(unsafe_code)]
fn driver_present() -> bool {
    // SAFETY: `is_culib_present` only tries `dlopen` on libcuda's usual names and closes what it
    // opened; it is `unsafe` because opening a library runs its initializers. libcuda's are
    // made to run in any process that links or loads it, and nothing else runs meanwhile
    // (the runner is single-threaded at this point).
    unsafe { cudarc::driver::sys::is_culib_present() }
}

/// One block of `BLOCK_SIZE` threads per `BLOCK_SIZE` indices.
fn launch_config(count: u32) -> LaunchConfig {
    LaunchConfig {
        grid_dim: (count.div_ceil(BLOCK_SIZE), 1, 1),
        block_dim: (BLOCK_SIZE, 1, 1),
        shared_mem_bytes: 0,
    }
}

/// Launches `function` with the given arguments twice (the first warms up), waiting for each,
/// and evaluates to the time of the second; `?` on a driver error.
macro_rules! timed_launch {
    ($stream:expr, $function:expr, $count:expr, $($arg:expr),+ $(,)?) => {{
        let mut elapsed = Duration::ZERO;
        for _ in 0..2 {
            let start = Instant::now();
            let mut builder = $stream.launch_builder($function);
            $(builder.arg($arg);)+
            launch(&mut builder, launch_config($count))?;
            $stream.synchronize()?;
            elapsed = start.elapsed();
        }
        elapsed
    }};
}

#[allow(unsafe_code)]
fn launch(builder: &mut LaunchArgs<'_>, config: LaunchConfig) -> Result<(), DriverError> {
    // SAFETY: every caller (`run_kernel`) pushes exactly the arguments of the entry point it
    // loaded, in order and with the PTX's types (u64 seed, u32 count, f32 for rates and
    // bounds, device pointers for buffers), as `kernels/src/lib.rs` declares them; every output
    // buffer holds `count × values_per_index` elements (the lighting kernel's block sums one
    // per block of the grid), the input CDF its `cdf_len` entries, all allocated on this
    // stream and alive until `synchronize` returns; and the grid is one-dimensional, as every
    // kernel requires. Each thread then writes only its own elements (the kernels' contract).
    unsafe { builder.launch(config) }.map(drop)
}

/// Runs `kernel` on the GPU and returns its output and the time of one launch.
fn run_kernel(
    stream: &Arc<CudaStream>,
    module: &Arc<CudaModule>,
    kernel: Kernel,
    parameters: &Parameters,
    samplers: &Samplers,
) -> Result<(Output, Duration), DriverError> {
    let function = module.load_function(kernel.entry_point())?;
    let seed = parameters.seed_of(kernel);
    let count = parameters.count;
    let len = count as usize * kernel.values_per_index();
    let f32_output = |out: Vec<f32>| Output::F32(kernel, out);
    match kernel {
        Kernel::SobolPoints | Kernel::CosineDirections => {
            let mut out = stream.alloc_zeros::<f32>(len)?;
            let time = timed_launch!(stream, &function, count, &seed, &count, &mut out);
            Ok((f32_output(stream.clone_dtoh(&out)?), time))
        }
        Kernel::ExponentialSamples => {
            let rate = parameters.rate;
            let mut out = stream.alloc_zeros::<f32>(len)?;
            let time = timed_launch!(stream, &function, count, &rate, &seed, &count, &mut out);
            Ok((f32_output(stream.clone_dtoh(&out)?), time))
        }
        Kernel::TableSamples => {
            let cdf = stream.clone_htod(&samplers.cdf)?;
            let cdf_len = samplers.cdf.len() as u32;
            let (min, max) = (parameters.table_min, parameters.table_max);
            let mut out = stream.alloc_zeros::<f32>(len)?;
            let time = timed_launch!(
                stream, &function, count, &cdf, &cdf_len, &min, &max, &seed, &count, &mut out
            );
            Ok((f32_output(stream.clone_dtoh(&out)?), time))
        }
        Kernel::ConeDirections => {
            let cos_theta_max = parameters.cos_theta_max;
            let mut out = stream.alloc_zeros::<f32>(len)?;
            let time = timed_launch!(
                stream,
                &function,
                count,
                &cos_theta_max,
                &seed,
                &count,
                &mut out
            );
            Ok((f32_output(stream.clone_dtoh(&out)?), time))
        }
        Kernel::LightingTerms => {
            let mut terms = stream.alloc_zeros::<f64>(len)?;
            let mut block_sums = stream.alloc_zeros::<f64>(parameters.block_count() as usize)?;
            let time = timed_launch!(
                stream,
                &function,
                count,
                &seed,
                &count,
                &mut terms,
                &mut block_sums
            );
            let output = Output::Lighting {
                terms: stream.clone_dtoh(&terms)?,
                block_sums: stream.clone_dtoh(&block_sums)?,
            };
            Ok((output, time))
        }
    }
}

fn rate(count: u32, time: Duration) -> String {
    let per_second = f64::from(count) / time.as_secs_f64().max(1e-9);
    if per_second >= 1e9 {
        format!("{:7.2} G/s", per_second / 1e9)
    } else {
        format!("{:7.2} M/s", per_second / 1e6)
    }
}

fn main() -> ExitCode {
    let arguments = match parse_arguments() {
        Ok(arguments) => arguments,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(2);
        }
    };
    if arguments.check_only {
        return check_only(&arguments);
    }
    if !driver_present() {
        println!("no CUDA driver found (libcuda.so): skipping the GPU comparison");
        return ExitCode::SUCCESS;
    }
    let context = match CudaContext::new(0) {
        Ok(context) => context,
        Err(error) => {
            println!(
                "CUDA driver found but no usable device ({error}): skipping the GPU comparison"
            );
            return ExitCode::SUCCESS;
        }
    };
    match run(&context, &arguments) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

/// `--check-ptx`: [`mc_gpu_runner::check_ptx`] on the file, one summary line or the problems.
fn check_only(arguments: &Arguments) -> ExitCode {
    let source = match std::fs::read_to_string(&arguments.ptx) {
        Ok(source) => source,
        Err(error) => {
            eprintln!("{}: {error}", arguments.ptx.display());
            return ExitCode::from(2);
        }
    };
    match mc_gpu_runner::check_ptx(&source) {
        Ok(summary) => {
            println!(
                "{}: PTX {} for {}, entry points {}; {} float add/sub/mul, all with explicit rounding \
                 (no ptxas fusion), {} explicit fma, no .ftz or .approx",
                arguments.ptx.display(),
                summary.version,
                summary.target,
                summary.entry_points.join(", "),
                summary.rounded_float_instructions,
                summary.explicit_fmas
            );
            ExitCode::SUCCESS
        }
        Err(problems) => {
            for problem in problems {
                eprintln!("{}: {problem}", arguments.ptx.display());
            }
            ExitCode::FAILURE
        }
    }
}

/// Every kernel, compared; `Ok(false)` if one exceeds its bound.
fn run(context: &Arc<CudaContext>, arguments: &Arguments) -> Result<bool, String> {
    let device = context.name().unwrap_or_else(|_| "?".to_string());
    let (major, minor) = context.compute_capability().unwrap_or((0, 0));
    let source = std::fs::read_to_string(&arguments.ptx).map_err(|error| {
        format!(
            "{}: {error} (build it with gpu/build-ptx.sh, or pass --ptx)",
            arguments.ptx.display()
        )
    })?;
    let stream = context.default_stream();
    let module = context
        .load_module(Ptx::from_src(source))
        .map_err(|error| format!("loading {}: {error}", arguments.ptx.display()))?;
    let parameters = Parameters::with_count(arguments.count);
    let samplers = Samplers::new(&parameters).map_err(|error| error.to_string())?;
    println!(
        "{device} (sm_{major}{minor}), {} indices per kernel, {BLOCK_SIZE} threads per block",
        parameters.count
    );
    let mut all_within = true;
    for kernel in Kernel::ALL {
        let (gpu, gpu_time) = run_kernel(&stream, &module, kernel, &parameters, &samplers)
            .map_err(|error| format!("{kernel}: {error}"))?;
        let start = Instant::now();
        let cpu = reference_of(kernel, &parameters, &samplers);
        let cpu_time = start.elapsed();
        let comparison = cpu.compare(&gpu);
        let bound = kernel.ulp_bound();
        let within = comparison.is_within(bound);
        all_within &= within;
        println!(
            "{:<20} GPU {}  CPU (1 core) {}  {}  [bound {bound} ulp] {}",
            kernel.entry_point(),
            rate(parameters.count, gpu_time),
            rate(parameters.count, cpu_time),
            comparison.values,
            if within { "ok" } else { "FAIL" }
        );
        if let (Some(sums), Output::Lighting { block_sums, .. }) = (comparison.block_sums, &gpu) {
            let mean = block_sums.iter().sum::<f64>() / f64::from(parameters.count);
            println!(
                "{:<20} block sums: {sums}; E ≈ {mean:.6} (exact 5π/3 = {SKY_IRRADIANCE:.6})",
                ""
            );
        }
    }
    println!(
        "{}",
        if all_within {
            "every kernel matches the CPU within its bound"
        } else {
            "SOME KERNELS DIFFER FROM THE CPU BEYOND THEIR BOUND"
        }
    );
    Ok(all_within)
}
