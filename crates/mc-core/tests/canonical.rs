//! `Canonical` (is every coordinate in [0, 1)?), `debug_assert_canonical!` (the check every
//! sampler makes in debug builds, naming the sampler and the value) and `Precision` (the
//! precision a point's type names).

use mc_core::{Canonical, Float, Precision};

fn edges<F: Float>() -> ([F; 5], [F; 7]) {
    let inside = [
        F::ZERO,
        -F::ZERO,
        F::min_positive_value(),
        F::HALF,
        F::ONE_MINUS_EPSILON,
    ];
    let outside = [
        F::ONE,
        F::ONE.next_up(),
        F::TWO,
        -F::min_positive_value(),
        F::nan(),
        F::infinity(),
        F::neg_infinity(),
    ];
    (inside, outside)
}

fn check<F: Float>() {
    let (inside, outside) = edges::<F>();
    for u in inside {
        assert!(u.is_canonical(), "[{}] {u:?} must be canonical", F::NAME);
        assert!([u, F::HALF].is_canonical() && [F::HALF, u, u].is_canonical());
    }
    // The smallest subnormal is canonical too.
    assert!(F::ZERO.next_up().is_canonical());
    for u in outside {
        assert!(
            !u.is_canonical(),
            "[{}] {u:?} must not be canonical",
            F::NAME
        );
        assert!(!([u, F::HALF].is_canonical()) && !([F::HALF, u].is_canonical()));
        assert!(!([F::HALF, F::HALF, u].is_canonical()));
    }
}

#[test]
fn canonical_is_every_coordinate_in_the_unit_interval() {
    check::<f32>();
    check::<f64>();
    let empty: [f64; 0] = [];
    assert!(empty.is_canonical());
}

struct Halve;

impl Halve {
    fn sample(&self, u: f64) -> f64 {
        mc_core::debug_assert_canonical!(u);
        0.5 * u
    }

    fn sample_2d(&self, u: [f32; 2]) -> f32 {
        mc_core::debug_assert_canonical!(u, "Halve::sample_2d");
        0.5 * (u[0] + u[1])
    }
}

#[test]
fn canonical_uniforms_pass_the_assertion() {
    let (inside, _) = edges::<f64>();
    for u in inside {
        assert_eq!(Halve.sample(u), 0.5 * u);
    }
    let (inside, _) = edges::<f32>();
    for u in inside {
        assert_eq!(Halve.sample_2d([u, u]), u);
    }
}

#[test]
#[cfg(debug_assertions)]
#[should_panic(expected = "Halve: the uniform 1.0 is outside [0, 1)")]
fn debug_builds_reject_one_naming_the_sampler_by_its_type() {
    Halve.sample(1.0);
}

#[test]
#[cfg(debug_assertions)]
#[should_panic(expected = "Halve: the uniform NaN is outside [0, 1)")]
fn debug_builds_reject_nan() {
    Halve.sample(f64::NAN);
}

#[test]
#[cfg(debug_assertions)]
#[should_panic(expected = "Halve::sample_2d: the uniform [0.5, -1e-30] is outside [0, 1)")]
fn debug_builds_reject_a_negative_coordinate_naming_the_sampler_as_told() {
    Halve.sample_2d([0.5, -1e-30]);
}

/// Release builds compile the check out: the sampler's own behaviour applies.
#[test]
#[cfg(not(debug_assertions))]
fn release_builds_do_not_check() {
    assert_eq!(Halve.sample(1.0), 0.5);
    assert!(Halve.sample(f64::NAN).is_nan());
}

fn precision_of<X: Precision>(_: X) -> &'static str {
    <X::Float as Float>::NAME
}

#[test]
fn points_name_their_precision() {
    use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
    assert_eq!(precision_of(0.5f32), "f32");
    assert_eq!(precision_of(0.5f64), "f64");
    assert_eq!(precision_of([0.5f32; 3]), "f32");
    assert_eq!(precision_of([0.5f64; 2]), "f64");
    assert_eq!(precision_of(Vec2::ZERO), "f32");
    assert_eq!(precision_of(Vec3::ZERO), "f32");
    assert_eq!(precision_of(DVec2::ZERO), "f64");
    assert_eq!(precision_of(DVec3::ZERO), "f64");
    // A float literal defaults to f64, as everywhere in Rust.
    assert_eq!(precision_of(0.5), "f64");
}
