//! mc-qmc's point sets (and plain uniforms): builders and the randomized-QMC validation rows.

use crate::registry::{Built, CliFloat, Params, PointsFn, count};
use crate::suite::Sizes;
use mc_core::Float;
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};
use std::sync::Arc;

/// The uniform density on the cube `[0, 1)^dims`, for points of `dims` coordinates.
fn cube_pdf<F: Float>(dims: usize) -> impl Fn(Point<F>) -> F + Send + Sync + 'static {
    move |x| match x {
        Point::Many(v) if v.len() == dims && v.iter().all(|c| *c >= F::ZERO && *c < F::ONE) => {
            F::ONE
        }
        _ => F::ZERO,
    }
}

fn point_of<F: Float, S: mc_qmc::PointSet<F>>(
    set: &S,
    index: u64,
    dims: usize,
) -> Result<Vec<F>, String> {
    (0..dims as u32)
        .map(|d| {
            set.sample(index, d)
                .map_err(|e| format!("point {index}: {e}"))
        })
        .collect()
}

/// A point set: no uniforms in, point `index` out through [`Built::points`].
fn point_set<F: CliFloat>(dims: usize, points: PointsFn<F>) -> Built<F> {
    Built {
        sampler: DynSampler::new(0, |_| Point::Many(Vec::new()), cube_pdf(dims)),
        cdf: None,
        pmf: None,
        points: Some(points),
        continuous: None,
        sweeper: None,
    }
}

fn to_u32(n: usize, what: &str) -> Result<u32, String> {
    u32::try_from(n).map_err(|_| format!("--{what}: {n} is more than 2³² − 1"))
}

fn dims_at_most(p: &Params, limit: usize, of: &str) -> Result<usize, String> {
    let dims = count(p, "dims")?;
    if dims > limit {
        return Err(format!(
            "--dims: {dims} is more than the {limit} dimensions of {of}"
        ));
    }
    Ok(dims)
}

pub fn uniform<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let dims = dims_at_most(p, 1 << 16, "uniform")?;
    Ok(Built::of(DynSampler::new(
        dims,
        |u: &[F]| Point::Many(u.to_vec()),
        cube_pdf(dims),
    )))
}

pub fn sobol<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = dims_at_most(p, 1024, "sobol")?;
    let scramble = match p.get("scramble").map_or("none", String::as_str) {
        "none" => mc_qmc::SobolScramble::None,
        "xor" => mc_qmc::SobolScramble::DigitalShift,
        "owen" => mc_qmc::SobolScramble::Owen,
        other => return Err(format!("--scramble: `{other}` is not none, xor or owen")),
    };
    let set = mc_qmc::Sobol::new(scramble, seed);
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn halton<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = dims_at_most(p, 1024, "halton")?;
    let scramble = match p.get("scramble").map_or("none", String::as_str) {
        "none" => mc_qmc::HaltonScramble::None,
        "permute" => mc_qmc::HaltonScramble::DigitPermutation,
        "owen" => mc_qmc::HaltonScramble::Owen,
        other => {
            return Err(format!(
                "--scramble: `{other}` is not none, permute or owen"
            ));
        }
    };
    let set = mc_qmc::Halton::new(scramble, seed);
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn owen_sobol<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = count(p, "dims")?;
    let set = mc_qmc::OwenSobol::new(seed);
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn kronecker<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = count(p, "dims")?;
    let set = mc_qmc::Kronecker::roberts(to_u32(dims, "dims")?, seed)
        .map_err(|e| format!("--dims: {e}"))?;
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn stratified<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let strata = to_u32(count(p, "strata")?, "strata")?;
    let dims = if p.contains_key("dims") {
        count(p, "dims")?
    } else {
        1
    };
    let set = match dims {
        1 => mc_qmc::Stratified::new_1d(strata, seed),
        2 => mc_qmc::Stratified::new_2d(strata, strata, seed),
        _ => return Err(format!("--dims: {dims} is not 1 or 2")),
    }
    .map_err(|e| format!("--strata: {e}"))?;
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn latin_hypercube<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = count(p, "dims")?;
    let set = mc_qmc::LatinHypercube::new(to_u32(count(p, "points")?, "points")?, seed)
        .map_err(|e| format!("--points: {e}"))?;
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

pub fn independent<F: CliFloat>(p: &Params, seed: u64) -> Result<Built<F>, String> {
    let dims = count(p, "dims")?;
    let set = mc_qmc::Independent::new(seed);
    Ok(point_set(
        dims,
        Arc::new(move |i| point_of::<F, _>(&set, i, dims)),
    ))
}

/// Plain uniforms need no row of their own: every other row draws them.
pub fn no_cases<F: CliFloat>(_: Sizes) -> Vec<Case<F>> {
    Vec::new()
}

/// Randomized QMC: over many seeds, one point of a scrambled set is uniform. Each "sample" is
/// a fresh seed (72 random bits from three uniforms); one row tests coordinate `min(dims−1, 3)`
/// of point 5 by KS, the other coordinates (0, 1) of point 3 by χ² on `[0, 1]²`. Sets whose point
/// i sits in stratum i (stratified, Latin hypercube) draw the index at random from the seed
/// (`points` of them), which makes it uniform.
fn randomized_rows<F: CliFloat>(
    s: Sizes,
    name: &'static str,
    pairs: &[(&str, &str)],
    dimensions: usize,
    points: Option<u64>,
) -> Vec<Case<F>> {
    let entry = crate::catalogue::find(name).unwrap_or_else(|e| unreachable!("{e}"));
    let params = crate::suite::params(pairs);
    let described = crate::suite::describe(pairs);
    let mut out = Vec::new();
    for two_d in [false, true] {
        let last = (dimensions - 1).min(3);
        let (index, dims) = if two_d {
            (3u64, [0usize, 1])
        } else {
            (5u64, [last, last])
        };
        let params = params.clone();
        let sampler = DynSampler::new(
            3,
            move |u: &[F]| {
                let seed = u.iter().fold(0u64, |acc, &v| {
                    (acc << 24) ^ (v.into_f64() * 16_777_216.0) as u64
                });
                let index = points.map_or(index, |n| mc_rng::mix64(seed) % n);
                let point = F::builder(entry)(&params, seed)
                    .ok()
                    .and_then(|b| b.points)
                    .and_then(|f| f(index).ok());
                match point {
                    Some(v) if two_d => Point::Planar(v[dims[0]], v[dims[1]]),
                    Some(v) => Point::Scalar(v[dims[0]]),
                    None => Point::Scalar(F::nan()),
                }
            },
            |x| match x {
                Point::Planar(a, b)
                    if (F::ZERO..F::ONE).contains(&a) && (F::ZERO..F::ONE).contains(&b) =>
                {
                    F::ONE
                }
                _ => F::ZERO,
            },
        );
        let check = if two_d {
            Check::Grid(Domain::rectangle((0.0, 1.0), (0.0, 1.0), 8, 8))
        } else {
            Check::Ks {
                label: "uniform over seeds".into(),
                cdf: Arc::new(|x: F| x.into_f64().clamp(0.0, 1.0)),
            }
        };
        let point = points.map_or_else(|| index.to_string(), |_| "random".to_string());
        let coordinates = if two_d {
            "0,1".to_string()
        } else {
            last.to_string()
        };
        out.push(
            Case::new(name, sampler)
                .params(format!("{described} point {point} dim {coordinates}"))
                .check(check, s.qmc_seeds),
        );
    }
    out
}

pub fn sobol_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let mut out = randomized_rows(s, "sobol", &[("dims", "4"), ("scramble", "xor")], 4, None);
    out.extend(randomized_rows(
        s,
        "sobol",
        &[("dims", "4"), ("scramble", "owen")],
        4,
        None,
    ));
    out
}

pub fn halton_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let mut out = randomized_rows(
        s,
        "halton",
        &[("dims", "4"), ("scramble", "permute")],
        4,
        None,
    );
    out.extend(randomized_rows(
        s,
        "halton",
        &[("dims", "4"), ("scramble", "owen")],
        4,
        None,
    ));
    out
}

pub fn owen_sobol_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    randomized_rows(s, "owen-sobol", &[("dims", "4")], 4, None)
}

pub fn kronecker_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    randomized_rows(s, "kronecker", &[("dims", "4")], 4, None)
}

pub fn stratified_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    randomized_rows(
        s,
        "stratified",
        &[("strata", "8"), ("dims", "2")],
        2,
        Some(64),
    )
}

pub fn latin_hypercube_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    randomized_rows(
        s,
        "latin-hypercube",
        &[("points", "16"), ("dims", "4")],
        4,
        Some(16),
    )
}

pub fn independent_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    randomized_rows(s, "independent", &[("dims", "4")], 4, None)
}
