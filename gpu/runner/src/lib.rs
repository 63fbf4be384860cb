//! The host side of the GPU package: the CPU reference of every kernel, and the comparison of
//! CPU and GPU outputs.
//!
//! The CPU reference ([`reference()`]) calls the same `mc_gpu_shared` functions the kernels call,
//! one index at a time, and lays the results out as the kernels do. [`compare`] measures how far
//! a GPU output is from it: the largest distance in ulps, where it is, and how many elements
//! differ in their bits. The binary (`main.rs`) launches the kernels and prints both.
//!
//! ```
//! use mc_gpu_runner::{Parameters, compare, reference};
//! let parameters = Parameters::quick();
//! let cpu = reference(&parameters).unwrap();
//! let again = reference(&parameters).unwrap();
//! for (first, second) in cpu.iter().zip(&again) {
//!     assert!(first.compare(second).is_identical());
//! }
//! ```
#![forbid(unsafe_code)]

use core::fmt;

use mc_gpu_shared::{
    BLOCK_SIZE, Exponential, InversionError, OwenSobol, TableCdf, TableError, UniformCone,
    WarpError,
};

/// One kernel of the PTX module: its entry point and what it writes per index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kernel {
    /// `sobol_points`: 2 × f32 per index.
    SobolPoints,
    /// `exponential_samples`: 1 × f32 per index.
    ExponentialSamples,
    /// `table_samples`: 1 × f32 per index.
    TableSamples,
    /// `cosine_directions`: 3 × f32 per index.
    CosineDirections,
    /// `cone_directions`: 3 × f32 per index.
    ConeDirections,
    /// `lighting_terms`: 1 × f64 per index, and one f64 sum per block of [`BLOCK_SIZE`].
    LightingTerms,
}

impl Kernel {
    /// Every kernel, in the order the runner launches them.
    pub const ALL: [Kernel; 6] = [
        Kernel::SobolPoints,
        Kernel::ExponentialSamples,
        Kernel::TableSamples,
        Kernel::CosineDirections,
        Kernel::ConeDirections,
        Kernel::LightingTerms,
    ];

    /// The PTX entry point (`.entry <name>`).
    pub const fn entry_point(self) -> &'static str {
        match self {
            Kernel::SobolPoints => "sobol_points",
            Kernel::ExponentialSamples => "exponential_samples",
            Kernel::TableSamples => "table_samples",
            Kernel::CosineDirections => "cosine_directions",
            Kernel::ConeDirections => "cone_directions",
            Kernel::LightingTerms => "lighting_terms",
        }
    }

    /// The values written per index (for `lighting_terms`, the per-index terms).
    pub const fn values_per_index(self) -> usize {
        match self {
            Kernel::SobolPoints => 2,
            Kernel::CosineDirections | Kernel::ConeDirections => 3,
            Kernel::ExponentialSamples | Kernel::TableSamples | Kernel::LightingTerms => 1,
        }
    }

    /// The PTX types of the entry point's parameters, in order, as the runner pushes them
    /// (`ptr` is a device pointer, `.u64 .ptr`).
    pub const fn ptx_parameters(self) -> &'static [&'static str] {
        match self {
            Kernel::SobolPoints | Kernel::CosineDirections => &["u64", "u32", "ptr"],
            Kernel::ExponentialSamples | Kernel::ConeDirections => &["f32", "u64", "u32", "ptr"],
            Kernel::TableSamples => &["ptr", "u32", "f32", "f32", "u64", "u32", "ptr"],
            Kernel::LightingTerms => &["u64", "u32", "ptr", "ptr"],
        }
    }

    /// The largest CPU/GPU distance in ulps this kernel is allowed: 0 for every kernel.
    ///
    /// Why 0: rustc's NVPTX backend does not contract `a·b + c` into a fused multiply-add
    /// unless fast-math is asked for (LLVM's `AllowFPOpFusion` stays at its default, and rustc
    /// emits no `contract` flags), and it then writes every f32/f64 `add`, `sub` and `mul` with
    /// an explicit `.rn` rounding, which forbids ptxas to fuse them either. Division and
    /// reciprocal are `div.rn`/`rcp.rn` (correctly rounded), square roots are libm's correctly
    /// rounded software routine (the host's is the hardware's, also correctly rounded), nothing
    /// is flushed to zero (`.ftz`) or approximated (`.approx`). `ci.sh` greps the PTX for
    /// every one of these, so a toolchain that starts fusing fails there, before a GPU is
    /// ever involved. The remaining math is integer hashing (Sobol) and table lookups.
    pub const fn ulp_bound(self) -> u64 {
        0
    }
}

impl fmt::Display for Kernel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.entry_point())
    }
}

/// What [`check_ptx`] found in a PTX module.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PtxSummary {
    /// The `.target` line's architecture (`sm_75`).
    pub target: String,
    /// The `.version` line's PTX ISA version (`6.3`).
    pub version: String,
    /// The `.entry` points, in the module's order.
    pub entry_points: Vec<String>,
    /// Floating-point instructions with an explicit `.rn` rounding (which ptxas may not fuse).
    pub rounded_float_instructions: usize,
    /// Explicit fused multiply-adds (`fma.rn`): correctly rounded, as the CPU's `mul_add`.
    pub explicit_fmas: usize,
}

/// Checks a PTX module (no GPU needed): every kernel of [`Kernel::ALL`] is an `.entry` with the
/// parameter types of [`Kernel::ptx_parameters`], and no instruction can make the GPU differ
/// from the CPU: no `add`/`sub`/`mul`/`mad`/`fma` on f32/f64 without an explicit rounding
/// modifier (ptxas may fuse those into an FMA), and nothing flushed to zero (`.ftz`) or
/// approximate (`.approx`, and `div.full`, which is within 2 ulps). This is what [`Kernel::ulp_bound`]'s 0 rests on.
///
/// # Errors
/// Every problem found, one message each.
pub fn check_ptx(source: &str) -> Result<PtxSummary, Vec<String>> {
    let mut problems = Vec::new();
    let directive = |name: &str| {
        source
            .lines()
            .find_map(|line| line.trim().strip_prefix(name))
            .map(|rest| rest.trim().to_string())
            .unwrap_or_default()
    };
    let mut summary = PtxSummary {
        target: directive(".target "),
        version: directive(".version "),
        entry_points: Vec::new(),
        rounded_float_instructions: 0,
        explicit_fmas: 0,
    };
    // Entry points and their parameter lists: `.entry name(` then `.param .TYPE [.ptr …] name,`
    // lines up to `)`.
    let mut lines = source.lines().enumerate();
    let mut signatures: Vec<(String, Vec<String>)> = Vec::new();
    while let Some((_, line)) = lines.next() {
        let Some(rest) = line.split(".entry ").nth(1) else {
            continue;
        };
        let name = rest.split('(').next().unwrap_or("").trim().to_string();
        let mut parameters = Vec::new();
        for (_, line) in lines.by_ref() {
            let line = line.trim();
            if line.starts_with(')') {
                break;
            }
            let mut words = line.split_whitespace();
            if words.next() == Some(".param") {
                let kind = words.next().unwrap_or("").trim_start_matches('.');
                let pointer = words.next() == Some(".ptr");
                parameters.push(if pointer { "ptr".into() } else { kind.into() });
            }
        }
        summary.entry_points.push(name.clone());
        signatures.push((name, parameters));
    }
    for kernel in Kernel::ALL {
        match signatures
            .iter()
            .find(|(name, _)| name == kernel.entry_point())
        {
            None => problems.push(format!("no `.entry {kernel}` in the PTX")),
            Some((_, parameters)) => {
                if parameters != kernel.ptx_parameters() {
                    problems.push(format!(
                        "`.entry {kernel}` takes ({}), the runner pushes ({})",
                        parameters.join(", "),
                        kernel.ptx_parameters().join(", ")
                    ));
                }
            }
        }
    }
    // Instructions: the first word of each line inside a function body.
    for (number, line) in source.lines().enumerate() {
        let Some(opcode) = line.split_whitespace().next() else {
            continue;
        };
        let mut parts = opcode.trim_end_matches(';').split('.');
        let operation = parts.next().unwrap_or("");
        let modifiers: Vec<&str> = parts.collect();
        let is_float = modifiers.iter().any(|m| matches!(*m, "f32" | "f64"));
        if !is_float {
            continue;
        }
        if modifiers
            .iter()
            .any(|m| matches!(*m, "ftz" | "approx" | "full"))
        {
            problems.push(format!(
                "line {}: `{opcode}` is flushed or approximate",
                number + 1
            ));
        }
        if matches!(operation, "add" | "sub" | "mul" | "mad" | "fma") {
            let rounded = modifiers
                .iter()
                .any(|m| matches!(*m, "rn" | "rz" | "rm" | "rp"));
            if !rounded {
                problems.push(format!(
                    "line {}: `{opcode}` has no rounding modifier, so ptxas may fuse it",
                    number + 1
                ));
            } else if operation == "fma" {
                summary.explicit_fmas += 1;
            } else {
                summary.rounded_float_instructions += 1;
            }
        }
    }
    if problems.is_empty() {
        Ok(summary)
    } else {
        Err(problems)
    }
}

/// The parameters of one run of every kernel.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    /// Indices `0..count` per kernel.
    pub count: u32,
    /// The Owen-scrambling seed (each kernel uses `seed + k` for its position `k` in
    /// [`Kernel::ALL`], so that no two kernels draw the same points).
    pub seed: u64,
    /// The exponential's rate λ.
    pub rate: f32,
    /// The table's (unnormalized) bin weights, over `[table_min, table_max]`.
    pub table_weights: Vec<f64>,
    /// The table's lower end.
    pub table_min: f32,
    /// The table's upper end.
    pub table_max: f32,
    /// The cone's cos θmax.
    pub cos_theta_max: f32,
}

impl Parameters {
    /// The runner's default: `count` indices, seed 2026, λ = 2, a 64-bin table with zero bins
    /// on `[−1, 3]`, a cone of half-angle 60°.
    pub fn with_count(count: u32) -> Self {
        // A bumpy table with every fourth bin empty, so that zero-mass bins are skipped.
        let table_weights = (0..64u32)
            .map(|i| {
                if i % 4 == 3 {
                    0.0
                } else {
                    1.0 + f64::from(i % 7) * 0.5
                }
            })
            .collect();
        Self {
            count,
            seed: 2026,
            rate: 2.0,
            table_weights,
            table_min: -1.0,
            table_max: 3.0,
            cos_theta_max: 0.5,
        }
    }

    /// A small run (4096 indices, 16 blocks), for tests.
    pub fn quick() -> Self {
        Self::with_count(4096)
    }

    /// The seed kernel `kernel` uses.
    pub fn seed_of(&self, kernel: Kernel) -> u64 {
        let position = Kernel::ALL.iter().position(|&k| k == kernel).unwrap_or(0);
        self.seed.wrapping_add(position as u64)
    }

    /// The number of blocks of [`BLOCK_SIZE`] threads that cover `count` indices.
    pub fn block_count(&self) -> u32 {
        self.count.div_ceil(BLOCK_SIZE)
    }
}

/// A parameter the samplers refuse.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ParameterError {
    /// The exponential's rate.
    Rate(InversionError),
    /// The table's weights.
    Weights(WeightsError),
    /// The table's CDF or domain.
    Table(TableError),
    /// The cone.
    Cone(WarpError),
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Rate(error) => write!(f, "exponential: {error}"),
            Self::Weights(error) => write!(f, "table: {error}"),
            Self::Table(error) => write!(f, "table: {error}"),
            Self::Cone(error) => write!(f, "cone: {error}"),
        }
    }
}

impl std::error::Error for ParameterError {}

/// Table weights that do not make a density.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WeightsError {
    /// No weights.
    Empty,
    /// A weight is negative, NaN or infinite.
    InvalidWeight {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Every weight is 0, or their sum overflows.
    NoMass {
        /// The sum.
        sum: f64,
    },
}

impl fmt::Display for WeightsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("no weights: at least one bin is needed"),
            Self::InvalidWeight { index, value } => {
                write!(f, "weight[{index}] = {value}: must be finite and ≥ 0")
            }
            Self::NoMass { sum } => write!(f, "the weights sum to {sum}: must be finite and > 0"),
        }
    }
}

impl std::error::Error for WeightsError {}

/// The normalized CDF of `weights`, `n + 1` entries, accumulated in f64 as
/// `mc_inversion::PiecewiseConstant1D` accumulates its own: running sums divided by their
/// total, clamped to 1, the last entry exactly 1.
///
/// # Errors
/// [`WeightsError`] for no weights, a negative or non-finite weight, or no total mass.
pub fn cdf_from_weights(weights: &[f64]) -> Result<Vec<f64>, WeightsError> {
    if weights.is_empty() {
        return Err(WeightsError::Empty);
    }
    if let Some((index, &value)) = weights
        .iter()
        .enumerate()
        .find(|(_, w)| !(w.is_finite() && **w >= 0.0))
    {
        return Err(WeightsError::InvalidWeight { index, value });
    }
    let sum = weights.iter().fold(0.0, |acc, &w| acc + w);
    if !(sum.is_finite() && sum > 0.0) {
        return Err(WeightsError::NoMass { sum });
    }
    let mut cdf = Vec::with_capacity(weights.len() + 1);
    cdf.push(0.0);
    let mut running = 0.0;
    for &w in weights {
        running += w;
        cdf.push((running / sum).min(1.0));
    }
    if let Some(last) = cdf.last_mut() {
        *last = 1.0;
    }
    Ok(cdf)
}

/// The validated samplers of a run, as the kernels build them.
#[derive(Clone, Debug, PartialEq)]
pub struct Samplers {
    /// The exponential of rate [`Parameters::rate`].
    pub exponential: Exponential<f32>,
    /// The table's CDF (upload this to the device).
    pub cdf: Vec<f64>,
    /// The cone of [`Parameters::cos_theta_max`].
    pub cone: UniformCone<f32>,
}

impl Samplers {
    /// Builds and checks every sampler of `parameters`.
    ///
    /// # Errors
    /// The first [`ParameterError`] met.
    pub fn new(parameters: &Parameters) -> Result<Self, ParameterError> {
        let exponential = Exponential::new(parameters.rate).map_err(ParameterError::Rate)?;
        let cdf = cdf_from_weights(&parameters.table_weights).map_err(ParameterError::Weights)?;
        TableCdf::new(&cdf, parameters.table_min, parameters.table_max)
            .map_err(ParameterError::Table)?;
        let cone = UniformCone::new(parameters.cos_theta_max).map_err(ParameterError::Cone)?;
        Ok(Self {
            exponential,
            cdf,
            cone,
        })
    }
}

/// What one kernel writes, in the order it writes it.
#[derive(Clone, Debug, PartialEq)]
pub enum Output {
    /// f32 values, [`Kernel::values_per_index`] per index.
    F32(Kernel, Vec<f32>),
    /// The lighting kernel's per-index terms and per-block sums.
    Lighting {
        /// `terms[i]`, one per index.
        terms: Vec<f64>,
        /// `block_sums[b]`, one per block of [`BLOCK_SIZE`] indices.
        block_sums: Vec<f64>,
    },
}

impl Output {
    /// The kernel that wrote it.
    pub fn kernel(&self) -> Kernel {
        match self {
            Output::F32(kernel, _) => *kernel,
            Output::Lighting { .. } => Kernel::LightingTerms,
        }
    }

    /// The comparison with `other` (the CPU's output with the GPU's): one [`Report`] for the
    /// values, and for the lighting kernel a second one for the block sums. Outputs of
    /// different kernels compare as a length mismatch.
    pub fn compare(&self, other: &Output) -> Comparison {
        match (self, other) {
            (Output::F32(a, x), Output::F32(b, y)) if a == b => Comparison {
                values: compare(x, y),
                block_sums: None,
            },
            (
                Output::Lighting {
                    terms: x,
                    block_sums: xs,
                },
                Output::Lighting {
                    terms: y,
                    block_sums: ys,
                },
            ) => Comparison {
                values: compare(x, y),
                block_sums: Some(compare(xs, ys)),
            },
            _ => Comparison {
                values: compare::<f32>(&[0.0], &[]),
                block_sums: None,
            },
        }
    }
}

/// The comparison of one kernel's CPU and GPU outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Comparison {
    /// The per-index values.
    pub values: Report,
    /// The per-block sums (the lighting kernel only).
    pub block_sums: Option<Report>,
}

impl Comparison {
    /// Whether everything is within `max_ulps` (and the lengths match).
    pub fn is_within(&self, max_ulps: u64) -> bool {
        self.values.is_within(max_ulps) && self.block_sums.is_none_or(|r| r.is_within(max_ulps))
    }

    /// Bit for bit the same.
    pub fn is_identical(&self) -> bool {
        self.values.is_identical() && self.block_sums.is_none_or(|r| r.is_identical())
    }
}

/// The CPU reference of every kernel of [`Kernel::ALL`], in that order: the kernels' own
/// per-index functions, called for indices `0..count`.
///
/// # Errors
/// [`ParameterError`] if a sampler refuses its parameters.
pub fn reference(parameters: &Parameters) -> Result<Vec<Output>, ParameterError> {
    let samplers = Samplers::new(parameters)?;
    Ok(Kernel::ALL
        .iter()
        .map(|&kernel| reference_of(kernel, parameters, &samplers))
        .collect())
}

/// The CPU reference of one kernel (see [`reference()`]).
pub fn reference_of(kernel: Kernel, parameters: &Parameters, samplers: &Samplers) -> Output {
    let points = OwenSobol::new(parameters.seed_of(kernel));
    let indices = 0..parameters.count;
    match kernel {
        Kernel::SobolPoints => Output::F32(
            kernel,
            indices
                .flat_map(|i| mc_gpu_shared::sobol_point(&points, i))
                .collect(),
        ),
        Kernel::ExponentialSamples => Output::F32(
            kernel,
            indices
                .map(|i| mc_gpu_shared::exponential_sample(&samplers.exponential, &points, i))
                .collect(),
        ),
        Kernel::TableSamples => {
            // Validated in `Samplers::new`; a refusal here would be a bug, and shows as NaN
            // exactly as the kernel writes it.
            let table = TableCdf::new(&samplers.cdf, parameters.table_min, parameters.table_max);
            Output::F32(
                kernel,
                indices
                    .map(|i| match &table {
                        Ok(table) => mc_gpu_shared::table_sample(table, &points, i),
                        Err(_) => f32::NAN,
                    })
                    .collect(),
            )
        }
        Kernel::CosineDirections => Output::F32(
            kernel,
            indices
                .flat_map(|i| mc_gpu_shared::cosine_direction(&points, i))
                .collect(),
        ),
        Kernel::ConeDirections => Output::F32(
            kernel,
            indices
                .flat_map(|i| mc_gpu_shared::cone_direction(&samplers.cone, &points, i))
                .collect(),
        ),
        Kernel::LightingTerms => {
            let terms: Vec<f64> = indices
                .map(|i| mc_gpu_shared::lighting_term(&points, i))
                .collect();
            let block_sums = terms
                .chunks(BLOCK_SIZE as usize)
                .map(mc_gpu_shared::block_sum)
                .collect();
            Output::Lighting { terms, block_sums }
        }
    }
}

/// A floating-point element [`compare`] can measure.
pub trait Element: Copy {
    /// The distance to `other` in ulps (`mc_core::ulp::ulp_distance`: `−0 = +0`, `u64::MAX`
    /// when exactly one side is NaN); 0 when both are NaN, whatever their payloads (a GPU's
    /// canonical NaN is not the CPU's).
    fn ulps_to(self, other: Self) -> u64;
    /// The same bits, or both NaN.
    fn same_as(self, other: Self) -> bool;
}

macro_rules! element {
    ($t:ty) => {
        impl Element for $t {
            #[inline]
            fn ulps_to(self, other: Self) -> u64 {
                if self.is_nan() && other.is_nan() {
                    0
                } else {
                    mc_core::ulp::ulp_distance(self, other)
                }
            }
            #[inline]
            fn same_as(self, other: Self) -> bool {
                self.to_bits() == other.to_bits() || (self.is_nan() && other.is_nan())
            }
        }
    };
}
element!(f32);
element!(f64);

/// How far a GPU output is from the CPU's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Report {
    /// The elements compared: the shorter length.
    pub compared: usize,
    /// The CPU output's length.
    pub cpu_len: usize,
    /// The GPU output's length.
    pub gpu_len: usize,
    /// The elements whose bits differ (NaN on both sides counts as the same; `−0` against `+0`
    /// differs, at 0 ulps).
    pub differing: usize,
    /// The largest distance in ulps (`u64::MAX` for a number against a NaN).
    pub max_ulps: u64,
    /// The first element at that largest distance, if any element differs.
    pub worst_index: Option<usize>,
}

impl Report {
    /// The lengths match and no element is more than `max_ulps` away.
    pub fn is_within(&self, max_ulps: u64) -> bool {
        self.cpu_len == self.gpu_len && self.max_ulps <= max_ulps
    }

    /// The lengths match and every element has the same bits.
    pub fn is_identical(&self) -> bool {
        self.cpu_len == self.gpu_len && self.differing == 0
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.cpu_len != self.gpu_len {
            write!(
                f,
                "LENGTHS DIFFER (cpu {}, gpu {}); ",
                self.cpu_len, self.gpu_len
            )?;
        }
        match self.worst_index {
            None => write!(f, "max 0 ulp, identical ({} values)", self.compared),
            Some(index) => {
                let ulps = if self.max_ulps == u64::MAX {
                    "NaN".to_string()
                } else {
                    self.max_ulps.to_string()
                };
                write!(
                    f,
                    "max {ulps} ulp at [{index}], {} of {} values differ",
                    self.differing, self.compared
                )
            }
        }
    }
}

/// Compares a GPU output with the CPU's, element by element: the largest distance in ulps, the
/// first index where it occurs, and how many elements differ in their bits. Elements past the
/// shorter length are not compared; [`Report::is_within`] fails on a length mismatch.
pub fn compare<T: Element>(cpu: &[T], gpu: &[T]) -> Report {
    let mut report = Report {
        compared: cpu.len().min(gpu.len()),
        cpu_len: cpu.len(),
        gpu_len: gpu.len(),
        differing: 0,
        max_ulps: 0,
        worst_index: None,
    };
    for (index, (&c, &g)) in cpu.iter().zip(gpu).enumerate() {
        if c.same_as(g) {
            continue;
        }
        report.differing += 1;
        let ulps = c.ulps_to(g);
        if report.worst_index.is_none() || ulps > report.max_ulps {
            report.max_ulps = ulps;
            report.worst_index = Some(index);
        }
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values_of(output: &Output) -> Vec<f64> {
        match output {
            Output::F32(_, values) => values.iter().map(|&v| f64::from(v)).collect(),
            Output::Lighting { terms, .. } => terms.clone(),
        }
    }

    #[test]
    fn the_cpu_path_run_twice_reports_zero_difference() {
        let parameters = Parameters::quick();
        let first = reference(&parameters).unwrap();
        let second = reference(&parameters).unwrap();
        assert_eq!(first.len(), Kernel::ALL.len());
        for (a, b) in first.iter().zip(&second) {
            let comparison = a.compare(b);
            assert!(comparison.is_identical(), "{}: {comparison:?}", a.kernel());
            assert_eq!(comparison.values.max_ulps, 0);
            assert_eq!(comparison.values.differing, 0);
            assert_eq!(comparison.values.worst_index, None);
            assert_eq!(
                comparison.values.compared,
                parameters.count as usize * a.kernel().values_per_index()
            );
        }
    }

    #[test]
    fn outputs_have_the_kernels_layout_and_are_finite() {
        let parameters = Parameters::quick();
        for output in reference(&parameters).unwrap() {
            let kernel = output.kernel();
            let values = values_of(&output);
            assert_eq!(values.len(), 4096 * kernel.values_per_index(), "{kernel}");
            assert!(values.iter().all(|v| v.is_finite()), "{kernel}");
            if let Output::Lighting { block_sums, .. } = &output {
                assert_eq!(block_sums.len(), 16);
            }
        }
    }

    #[test]
    fn a_perturbed_copy_reports_the_perturbation() {
        let parameters = Parameters::quick();
        let cpu = reference(&parameters).unwrap();
        let Output::F32(kernel, values) = &cpu[3] else {
            panic!("cosine directions are f32")
        };
        assert_eq!(*kernel, Kernel::CosineDirections);
        let mut gpu = values.clone();
        // Three perturbations of 1, 5 and 2 ulps: the worst is the 5 at index 100.
        gpu[7] = gpu[7].next_up();
        for _ in 0..5 {
            gpu[100] = gpu[100].next_down();
        }
        gpu[2000] = gpu[2000].next_up().next_up();
        let report = compare(values, &gpu);
        assert_eq!(report.differing, 3);
        assert_eq!(report.max_ulps, 5);
        assert_eq!(report.worst_index, Some(100));
        assert!(report.is_within(5));
        assert!(!report.is_within(4));
        assert!(!report.is_identical());
    }

    #[test]
    fn a_perturbed_block_sum_is_reported() {
        let parameters = Parameters::quick();
        let cpu = reference(&parameters).unwrap();
        let mut gpu = cpu[5].clone();
        let Output::Lighting { block_sums, .. } = &mut gpu else {
            panic!("the lighting kernel is last")
        };
        block_sums[9] = block_sums[9].next_up();
        let comparison = cpu[5].compare(&gpu);
        assert!(comparison.values.is_identical());
        let sums = comparison.block_sums.unwrap();
        assert_eq!(
            (sums.differing, sums.max_ulps, sums.worst_index),
            (1, 1, Some(9))
        );
        assert!(!comparison.is_within(0));
    }

    #[test]
    fn nan_signed_zero_and_length_edge_cases() {
        // NaN against NaN (any payload) is agreement; against a number it is the worst case.
        let quiet = f32::NAN;
        let other_nan = f32::from_bits(0x7fff_ffff);
        let report = compare(&[quiet, 1.0], &[other_nan, 1.0]);
        assert!(report.is_identical());
        let report = compare(&[1.0f32, 2.0], &[1.0, f32::NAN]);
        assert_eq!((report.max_ulps, report.worst_index), (u64::MAX, Some(1)));
        assert!(!report.is_within(u64::MAX - 1));
        // −0 against +0: the bits differ, at 0 ulps.
        let report = compare(&[0.0f64], &[-0.0]);
        assert_eq!((report.differing, report.max_ulps), (1, 0));
        assert!(report.is_within(0) && !report.is_identical());
        // A short GPU output never passes.
        let report = compare(&[1.0f64, 2.0], &[1.0]);
        assert_eq!(report.compared, 1);
        assert!(!report.is_within(u64::MAX) && !report.is_identical());
        assert!(report.to_string().starts_with("LENGTHS DIFFER"));
    }

    #[test]
    fn the_lighting_terms_estimate_the_sky_irradiance() {
        let parameters = Parameters::with_count(1 << 14);
        let samplers = Samplers::new(&parameters).unwrap();
        let Output::Lighting { terms, block_sums } =
            reference_of(Kernel::LightingTerms, &parameters, &samplers)
        else {
            panic!("lighting output")
        };
        let mean = block_sums.iter().sum::<f64>() / terms.len() as f64;
        // Owen-scrambled Sobol on a smooth integrand: the error of 2¹⁴ points is far below
        // 10⁻³ (the terms lie in [π, 2π], the Monte Carlo standard error alone would be
        // about 0.9/128 ≈ 7·10⁻³, and QMC does much better).
        assert!(
            (mean - mc_gpu_shared::SKY_IRRADIANCE).abs() <= 1e-3,
            "{mean}"
        );
    }

    /// A PTX module with every entry point, in the layout LLVM writes.
    fn synthetic_ptx(body: &str) -> String {
        let mut ptx = String::from(".version 6.3\n.target sm_75\n.address_size 64\n");
        for kernel in Kernel::ALL {
            let name = kernel.entry_point();
            ptx.push_str(&format!(".visible .entry {name}(\n"));
            let parameters: Vec<String> = kernel
                .ptx_parameters()
                .iter()
                .enumerate()
                .map(|(i, kind)| match *kind {
                    "ptr" => format!("\t.param .u64 .ptr .align 1 {name}_param_{i}"),
                    kind => format!("\t.param .{kind} {name}_param_{i}"),
                })
                .collect();
            ptx.push_str(&parameters.join(",\n"));
            ptx.push_str(&format!("\n)\n{{\n{body}\n\tret;\n}}\n"));
        }
        ptx
    }

    #[test]
    fn check_ptx_accepts_rounded_arithmetic_and_every_entry_point() {
        let ptx = synthetic_ptx(
            "\tmul.rn.f32 \t%f1, %f2, %f3;\n\tadd.rn.f64 \t%fd1, %fd2, %fd3;\n\tfma.rn.f32 %f4, %f1, %f2, %f3;\n\tadd.s64 %rd1, %rd2, %rd3;",
        );
        let summary = check_ptx(&ptx).unwrap();
        assert_eq!(summary.target, "sm_75");
        assert_eq!(summary.version, "6.3");
        assert_eq!(summary.entry_points.len(), Kernel::ALL.len());
        assert_eq!(summary.rounded_float_instructions, 2 * Kernel::ALL.len());
        assert_eq!(summary.explicit_fmas, Kernel::ALL.len());
    }

    #[test]
    fn check_ptx_refuses_fusable_flushed_or_missing_kernels() {
        for bad in [
            "\tmul.f32 %f1, %f2, %f3;",
            "\tadd.f64 %fd1, %fd2, %fd3;",
            "\tmad.rn.ftz.f32 %f1, %f2, %f3, %f4;",
            "\tsqrt.approx.f32 %f1, %f2;",
            "\tdiv.full.f32 %f1, %f2, %f3;",
        ] {
            let problems = check_ptx(&synthetic_ptx(bad)).unwrap_err();
            assert_eq!(problems.len(), Kernel::ALL.len(), "{bad}: {problems:?}");
        }
        let missing = synthetic_ptx("").replace(".entry table_samples(", ".entry tables(");
        let problems = check_ptx(&missing).unwrap_err();
        assert_eq!(
            problems,
            vec!["no `.entry table_samples` in the PTX".to_string()]
        );
        let reordered = synthetic_ptx("").replace(
            "\t.param .f32 exponential_samples_param_0",
            "\t.param .u32 exponential_samples_param_0",
        );
        let problems = check_ptx(&reordered).unwrap_err();
        assert_eq!(problems.len(), 1);
        assert!(problems[0].contains("exponential_samples"), "{problems:?}");
    }

    /// The PTX `build-ptx.sh` built, when there is one (`ci.sh` sets `MC_GPU_PTX`).
    #[test]
    fn the_built_ptx_passes_the_check() {
        let Some(path) = std::env::var_os("MC_GPU_PTX") else {
            return;
        };
        let source = std::fs::read_to_string(&path).unwrap();
        let summary = check_ptx(&source).unwrap();
        assert!(summary.rounded_float_instructions > 0);
        let mut entry_points = summary.entry_points.clone();
        entry_points.sort();
        let mut expected: Vec<&str> = Kernel::ALL.iter().map(|k| k.entry_point()).collect();
        expected.sort();
        assert_eq!(entry_points, expected);
        // The same module with one multiply left free to fuse, and with one kernel renamed,
        // is refused: the check can fail on the real thing, not only on synthetic input.
        let fusable = source.replacen("mul.rn.f32", "mul.f32", 1);
        assert_eq!(check_ptx(&fusable).unwrap_err().len(), 1);
        let renamed = source.replacen(".entry cone_directions(", ".entry cones(", 1);
        assert_eq!(
            check_ptx(&renamed).unwrap_err(),
            vec!["no `.entry cone_directions` in the PTX".to_string()]
        );
    }

    #[test]
    fn the_cdf_matches_the_weights_and_refuses_bad_ones() {
        let cdf = cdf_from_weights(&[1.0, 0.0, 3.0]).unwrap();
        assert_eq!(cdf, vec![0.0, 0.25, 0.25, 1.0]);
        assert_eq!(cdf_from_weights(&[]), Err(WeightsError::Empty));
        assert_eq!(
            cdf_from_weights(&[1.0, -2.0]),
            Err(WeightsError::InvalidWeight {
                index: 1,
                value: -2.0
            })
        );
        assert_eq!(
            cdf_from_weights(&[0.0, 0.0]),
            Err(WeightsError::NoMass { sum: 0.0 })
        );
        let mut parameters = Parameters::quick();
        parameters.rate = -1.0;
        assert!(matches!(
            Samplers::new(&parameters),
            Err(ParameterError::Rate(_))
        ));
        parameters.rate = 1.0;
        parameters.cos_theta_max = 1.0;
        assert!(matches!(
            Samplers::new(&parameters),
            Err(ParameterError::Cone(_))
        ));
    }
}
