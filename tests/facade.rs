//! The facade re-exports each member crate behind its feature.

#[cfg(feature = "rng")]
#[test]
fn rng_is_reexported_and_matches_the_reference() {
    let mut rng = montecarlo::Pcg32::new(42, 54);
    assert_eq!(rng.next_u32(), 0xa15c02b7);
    let x: f32 = montecarlo::rng::Pcg32::from_seed_and_index(1, 2).uniform();
    assert!(x < 1.0);
}

#[test]
fn core_is_always_there() {
    use montecarlo::Float;
    assert_eq!(f32::ONE_MINUS_EPSILON, 1.0 - f32::EPSILON / 2.0);
}
