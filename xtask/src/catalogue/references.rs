//! What the catalogue's continuous 1D entries carry for the crate-level checks and the stress
//! sweep ([`Continuous1D`], [`Swept`]), and the f64 reference inverses the sweep measures the
//! f32 samplers against, computed independently of the crates (different algebraic forms
//! where the crate's would lose digits, a Newton polish where the inverse is a root), or the
//! crate's own f64 sampler where its accuracy is measured elsewhere ([`own_f64`]).
//!
//! Every reference reads the swept parameters as f32 (what the f32 sampler is built from) and
//! widens them, so that reference and sampler describe the same distribution.

use crate::registry::{Params, build, list, scalar, scalar_or};

/// An inverse CDF evaluated in f64.
pub type Reference = Box<dyn Fn(f64) -> f64 + Sync>;

/// What a continuous 1D entry adds to the catalogue: the bound it states and the parameter sets
/// every generic check (`catalogue`'s tests) and the stress sweep run on.
#[derive(Clone, Copy)]
pub struct Continuous1D {
    /// `|invert(sample(u)) − u| ≤ bound·(ε_F + pdf(x)·ulp(x))`, the round-trip bound the crate
    /// states (ε_F = 2⁻²³ or 2⁻⁵²).
    pub round_trip_bound: f64,
    /// Parameter sets of the generic checks (grid invariants, normalization, cdf against the
    /// integral of the pdf, round trips, f32 against f64), from ordinary to extreme. The f64
    /// checks read each value through f32 first, so that both precisions draw from one
    /// distribution.
    #[cfg_attr(
        not(test),
        expect(dead_code, reason = "read by the catalogue's tests only")
    )]
    pub checked: &'static [&'static [(&'static str, &'static str)]],
    /// The subjects of the exhaustive f32 sweep (`cargo xtask stress`).
    pub swept: fn() -> Vec<Swept>,
    /// The ulp error allowed against the sweep's f64 reference.
    pub ulp_limit: u64,
}

/// One subject of the exhaustive f32 sweep.
pub struct Swept {
    /// The row name in the stress report.
    pub label: String,
    /// The f32 parameters.
    pub params: Params,
    /// Swept with the quick plan even in a full run (a secondary parameter set, to keep the
    /// full sweep within minutes).
    pub always_quick: bool,
    /// The f64 reference inverse from the same parameters.
    pub reference: fn(&Params) -> Result<Reference, String>,
}

impl Swept {
    /// A subject from `(name, value)` pairs.
    pub fn new(
        label: &str,
        pairs: &[(&str, &str)],
        always_quick: bool,
        reference: fn(&Params) -> Result<Reference, String>,
    ) -> Self {
        Swept {
            label: label.to_string(),
            params: pairs
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect(),
            always_quick,
            reference,
        }
    }
}

/// `params` with every number (and every entry of a list) rounded to f32 and written back in
/// full f64 precision: the f64 twin of an f32 parameter set.
pub fn widened(params: &Params) -> Result<Params, String> {
    params
        .iter()
        .map(|(name, raw)| {
            let values: Result<Vec<String>, String> = raw
                .split(',')
                .map(|v| {
                    v.trim()
                        .parse::<f32>()
                        .map(|x| format!("{:?}", f64::from(x)))
                        .map_err(|_| format!("--{name}: `{v}` is not a number"))
                })
                .collect();
            Ok((name.clone(), values?.join(",")))
        })
        .collect()
}

fn f32_scalar(params: &Params, name: &str) -> Result<f64, String> {
    scalar::<f32>(params, name).map(f64::from)
}

fn f32_list(params: &Params, name: &str) -> Result<Vec<f64>, String> {
    Ok(list::<f32>(params, name)?
        .into_iter()
        .map(f64::from)
        .collect())
}

/// The table's domain `[min, max]` (default `[0, 1]`) in f32.
fn f32_domain(params: &Params) -> Result<(f64, f64), String> {
    Ok((
        f64::from(scalar_or::<f32>(params, "min", 0.0)?),
        f64::from(scalar_or::<f32>(params, "max", 1.0)?),
    ))
}

/// `x = −ln(1 − u)/λ` with `ln_1p`, exact enough in f64 for every f32 `u`.
pub fn exponential(params: &Params) -> Result<Reference, String> {
    let rate = f32_scalar(params, "rate")?;
    Ok(Box::new(move |u| -(-u).ln_1p() / rate))
}

/// `x = u^(1/a)` by `powf`, clamped as the sampler documents to the largest f32 below 1 and
/// to its smallest sample: 0 for `a = 1`; for `a < 1` the smallest positive f32 (whose
/// density `a·x^(a−1)` is finite for every accepted `a`); for `a > 1` where the density
/// `a·x^(a−1)` reaches 2⁻¹⁵⁰, below which it rounds to 0 in f32.
pub fn power_law(params: &Params) -> Result<Reference, String> {
    let exponent = f32_scalar(params, "exponent")?;
    let lowest = if exponent == 1.0 {
        0.0
    } else if exponent < 1.0 {
        f64::from(f32::from_bits(1))
    } else {
        (2f64.powi(-150) / exponent).powf(1.0 / (exponent - 1.0))
    };
    let highest = f64::from(1.0f32 - f32::EPSILON / 2.0);
    Ok(Box::new(move |u| {
        u.powf(1.0 / exponent).clamp(lowest, highest)
    }))
}

/// `x = −ln(1 − u(1 − e^(−k)))/λ`: through `ln_1p(u·expm1(−k))` below u = ½, and through
/// `ln((1 − u) + u·e^(−k))` above, where `1 − u` is exact and the argument is far from 1.
pub fn truncated_exponential(params: &Params) -> Result<Reference, String> {
    let (rate, max) = (f32_scalar(params, "rate")?, f32_scalar(params, "max")?);
    let k = rate * max;
    Ok(Box::new(move |u| {
        if u < 0.5 {
            -(u * (-k).exp_m1()).ln_1p() / rate
        } else {
            -((1.0 - u) + u * (-k).exp()).ln() / rate
        }
    }))
}

/// The root of `t(a(2 − t) + bt)/(a + b) = u`, polished by one Newton step.
pub fn linear_root(u: f64, a: f64, b: f64) -> f64 {
    if a == b {
        return u;
    }
    let denominator = a + ((1.0 - u) * a * a + u * b * b).sqrt();
    if denominator == 0.0 {
        return 0.0; // a = 0 and u = 0
    }
    let t0 = u * (a + b) / denominator;
    let cdf = t0 * (a * (2.0 - t0) + b * t0) / (a + b);
    let pdf = 2.0 * ((1.0 - t0) * a + t0 * b) / (a + b);
    if pdf > 0.0 {
        (t0 - (cdf - u) / pdf).clamp(0.0, 1.0)
    } else {
        t0
    }
}

/// The linear density's inverse: [`linear_root`] on the ends scaled to a maximum of 1.
pub fn linear(params: &Params) -> Result<Reference, String> {
    let (a, b) = (f32_scalar(params, "a")?, f32_scalar(params, "b")?);
    let scale = a.max(b);
    Ok(Box::new(move |u| linear_root(u, a / scale, b / scale)))
}

/// The tent's inverse: `r(√(2u) − 1)` below u = ⅛ (no cancellation: √(2u) ≤ ½),
/// `−r(1 − 2u)/(1 + √(2u))` up to ½, and the mirror images above.
pub fn tent(params: &Params) -> Result<Reference, String> {
    let radius = f32_scalar(params, "radius")?;
    Ok(Box::new(move |u| {
        if u < 0.5 {
            let v = 2.0 * u;
            if v <= 0.25 {
                radius * (v.sqrt() - 1.0)
            } else {
                -radius * (1.0 - v) / (1.0 + v.sqrt())
            }
        } else {
            let w = 2.0 - 2.0 * u; // 1 − v, exact
            if w <= 0.25 {
                radius * (1.0 - w.sqrt())
            } else {
                radius * (1.0 - w) / (1.0 + w.sqrt())
            }
        }
    }))
}

/// `min + h·(i + t)`. For `min > 0` the sum does not cancel; for the table on `[−119, 0]` it
/// does, by the same amount as in the crate, and its f64 error (~10⁻¹⁴) stays far below an
/// f32 ulp of the samples there (down to ~10⁻¹³ at the right end).
fn grid_point(min: f64, h: f64, i: usize, t: f64) -> f64 {
    min + h * (i as f64 + t)
}

/// A table's f64 CDF, accumulated like the crate documents (running sum over the total, in
/// order), recomputed here independently.
fn table_cdf(weights: &[f64]) -> Vec<f64> {
    let total: f64 = weights.iter().sum();
    let mut cdf = Vec::with_capacity(weights.len() + 1);
    let mut running = 0.0;
    cdf.push(0.0);
    for &w in weights {
        running += w;
        cdf.push((running / total).min(1.0));
    }
    let n = weights.len();
    cdf[n] = 1.0;
    cdf
}

/// The bin `i` with `C[i] ≤ u < C[i+1]` and the fraction of `u` inside it.
fn find_bin(cdf: &[f64], u: f64) -> (usize, f64) {
    let n = cdf.len() - 1;
    let i = cdf[1..n].partition_point(|&c| c <= u);
    let width = cdf[i + 1] - cdf[i];
    (
        i,
        if width > 0.0 {
            ((u - cdf[i]) / width).clamp(0.0, 1.0)
        } else {
            0.0
        },
    )
}

/// A piecewise-constant table's inverse: the bin, then linear inside it.
pub fn piecewise_constant(params: &Params) -> Result<Reference, String> {
    let values = f32_list(params, "values")?;
    let (min, max) = f32_domain(params)?;
    let cdf = table_cdf(&values);
    let h = (max - min) / values.len() as f64;
    Ok(Box::new(move |u| {
        let (i, t) = find_bin(&cdf, u);
        grid_point(min, h, i, t)
    }))
}

/// A piecewise-linear table's inverse: the segment, then [`linear_root`] inside it.
pub fn piecewise_linear(params: &Params) -> Result<Reference, String> {
    let nodes = f32_list(params, "values")?;
    let (min, max) = f32_domain(params)?;
    let masses: Vec<f64> = nodes.windows(2).map(|w| 0.5 * w[0] + 0.5 * w[1]).collect();
    let cdf = table_cdf(&masses);
    let h = (max - min) / masses.len() as f64;
    Ok(Box::new(move |u| {
        let (i, r) = find_bin(&cdf, u);
        let (a, b) = (nodes[i], nodes[i + 1]);
        let scale = a.max(b);
        let t = linear_root(r, a / scale, b / scale);
        grid_point(min, h, i, t)
    }))
}

/// The crate's own f64 sampler (built from the widened parameters) as the reference of its
/// f32 counterpart, at the same `u` (every f32 is an f64), except that `u = 0` is given as
/// 2⁻¹⁴⁹ when `zero_as_smallest_f32`: the samplers that read 0 as the smallest positive value
/// of their own type (Normal, LogNormal, Logistic) read it as 2⁻¹⁴⁹ in f32 and 2⁻¹⁰⁷⁴ in f64.
/// Their accuracy against 60-digit values is measured by `tests/normal_family.rs` and the
/// logistic tests: the row then checks that the f32 sampler is the f64 one rounded.
pub fn own_f64(
    name: &str,
    params: &Params,
    zero_as_smallest_f32: bool,
) -> Result<Reference, String> {
    let sampler = build::<f64>(name, &widened(params)?)?
        .continuous
        .ok_or_else(|| format!("`{name}` is not a continuous 1D sampler"))?;
    let smallest = f64::from(f32::from_bits(1));
    Ok(Box::new(move |u| {
        let u = if zero_as_smallest_f32 && u == 0.0 {
            smallest
        } else {
            u
        };
        sampler.sample(u)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::suite::params;

    #[test]
    fn references_agree_with_closed_forms() {
        let e = exponential(&params(&[("rate", "2")])).unwrap();
        assert!((e(0.5) - std::f64::consts::LN_2 / 2.0).abs() <= 1e-16);
        let t = truncated_exponential(&params(&[("rate", "1"), ("max", "2")])).unwrap();
        for u in [1e-30, 0.25, 0.5, 0.75, 1.0 - 1e-7] {
            let x = t(u);
            let cdf = (-x).exp_m1() / (-2.0f64).exp_m1();
            assert!(
                (cdf - u).abs() <= 1e-15 * u.max(1e-300) + 1e-300,
                "{u} {x} {cdf}"
            );
        }
        let tent = tent(&params(&[("radius", "1")])).unwrap();
        assert_eq!(tent(0.5), 0.0);
        assert!((tent(0.125) + 0.5).abs() <= 1e-16);
        assert!((tent(0.875) - 0.5).abs() <= 1e-16);
        assert!((linear_root(0.25, 0.0, 1.0) - 0.5).abs() <= 1e-16);
        let pc = piecewise_constant(&params(&[("values", "1,0,3"), ("max", "3")])).unwrap();
        assert_eq!(pc(0.25), 2.0);
        assert_eq!(pc(0.0), 0.0);
    }

    #[test]
    fn widened_parameters_are_the_f32_values() {
        let w = widened(&params(&[("rate", "3.7"), ("values", "0.1, 2")])).unwrap();
        assert_eq!(w["rate"], format!("{:?}", f64::from(3.7f32)));
        assert_eq!(w["values"], format!("{:?},2.0", f64::from(0.1f32)));
        assert!(widened(&params(&[("rate", "x")])).is_err());
    }
}
