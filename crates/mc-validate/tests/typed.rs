//! The one-call tests pass correct samplers and reject each kind of mutant.
//!
//! Seeds are fixed, so each verdict is deterministic; with fresh seeds a correct sampler would
//! be rejected at level 1e-3 one time in a thousand per test, and the mutants' p-values are
//! far below 1e-8.

use mc_hemisphere::{CosineHemisphere, UniformCone, UniformSphere};
use mc_inversion::{AliasTable, Exponential};
use mc_validate::mutant::{PerturbedSample, ScaledPdf, ShiftedIndex};
use mc_validate::{Domain, chi2_test, index_test, ks_test};

const ACCEPT: f64 = 1e-3;
const REJECT: f64 = 1e-8;

fn exponential_cdf(rate: f64) -> impl Fn(f64) -> f64 + Send + Sync + 'static {
    move |x| -(-rate * x).exp_m1()
}

#[test]
fn ks_accepts_the_exponential_and_rejects_a_perturbed_one() {
    let exponential = Exponential::<f64>::new(1.5).unwrap();
    let right = ks_test(&exponential, exponential_cdf(1.5), 50_000, 3);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    assert_eq!(right.samples, 50_000);
    assert_eq!(right.histogram.observed.iter().sum::<f64>(), 50_000.0);
    let perturbed = PerturbedSample::new(exponential, 0.1);
    let wrong = ks_test(&perturbed, exponential_cdf(1.5), 50_000, 3);
    assert!(wrong.rejects(REJECT), "p = {}", wrong.p_value);
    // f32 too, against the same f64 cdf.
    let exponential = Exponential::<f32>::new(1.5).unwrap();
    let cdf = exponential_cdf(1.5);
    let right = ks_test(&exponential, move |x: f32| cdf(x as f64), 50_000, 3);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
}

#[test]
fn chi2_accepts_the_warps_and_rejects_scaled_and_perturbed_ones() {
    let hemisphere = Domain::hemisphere(8, 8);
    let right = chi2_test::<f64, _>(&CosineHemisphere, &hemisphere, 200_000, 5);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    let right = chi2_test::<f32, _>(&CosineHemisphere, &hemisphere, 200_000, 5);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    let scaled = ScaledPdf::new(CosineHemisphere, 1.03);
    assert!(chi2_test::<f64, _>(&scaled, &hemisphere, 400_000, 5).rejects(REJECT));
    let sphere = Domain::sphere(8, 8);
    let right = chi2_test::<f64, _>(&UniformSphere, &sphere, 200_000, 5);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    let perturbed = PerturbedSample::new(UniformSphere, 0.1);
    let wrong = chi2_test::<f64, _>(&perturbed, &sphere, 200_000, 5);
    assert!(wrong.rejects(REJECT), "p = {}", wrong.p_value);
    let cone = UniformCone::<f64>::new(0.8).unwrap();
    let right = chi2_test(&cone, &Domain::cone(0.8, 6, 8), 200_000, 5);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    let wrong = chi2_test(
        &ScaledPdf::new(cone, 0.97),
        &Domain::cone(0.8, 6, 8),
        400_000,
        5,
    );
    assert!(wrong.rejects(REJECT), "p = {}", wrong.p_value);
}

#[test]
fn chi2_on_the_line() {
    let exponential = Exponential::<f64>::new(1.0).unwrap();
    // Mass beyond x = 8 (e⁻⁸ ≈ 3.4e-4) falls into the outside cell, whose expected count is 0:
    // a truncated domain is rejected, which is the point of the outside cell.
    let truncated = chi2_test(&exponential, &Domain::line(0.0, 8.0, 32), 100_000, 9);
    assert!(truncated.rejects(REJECT), "p = {}", truncated.p_value);
    let whole = chi2_test(&exponential, &Domain::line(0.0, 60.0, 240), 100_000, 9);
    assert!(!whole.rejects(ACCEPT), "p = {}", whole.p_value);
}

#[test]
fn index_test_accepts_the_alias_table_and_rejects_a_shifted_one() {
    let weights = [1.0, 2.0, 3.0, 4.0, 0.0, 5.0];
    let probabilities: Vec<f64> = weights.iter().map(|w| w / 15.0).collect();
    let table = AliasTable::<f64>::new(&weights).unwrap();
    let right = index_test(&table, &probabilities, 100_000, 11);
    assert!(!right.rejects(ACCEPT), "p = {}", right.p_value);
    let shifted = ShiftedIndex::new(table, weights.len(), 0.02);
    let wrong = index_test(&shifted, &probabilities, 100_000, 11);
    assert!(wrong.rejects(REJECT), "p = {}", wrong.p_value);
}

#[test]
fn outcomes_are_reproducible_and_nan_rejects() {
    let a = chi2_test::<f64, _>(&CosineHemisphere, &Domain::hemisphere(4, 4), 10_000, 1);
    let b = chi2_test::<f64, _>(&CosineHemisphere, &Domain::hemisphere(4, 4), 10_000, 1);
    assert_eq!(a.p_value.to_bits(), b.p_value.to_bits());
    let c = chi2_test::<f64, _>(&CosineHemisphere, &Domain::hemisphere(4, 4), 10_000, 2);
    assert_ne!(a.p_value.to_bits(), c.p_value.to_bits());
    let mut nan = a.clone();
    nan.p_value = f64::NAN;
    assert!(nan.rejects(0.01));
}
