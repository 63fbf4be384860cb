//! Accumulators and estimates survive serialization bit for bit: in serde_json's default
//! configuration and in a binary format (CBOR), with random values, empty and one-sample states,
//! and infinite variances.
#![cfg(feature = "serde")]

use mc_estimate::{Accumulator, Estimate};
use mc_rng::Pcg32;

fn random_accumulator(rng: &mut Pcg32) -> Accumulator {
    let mut accumulator = Accumulator::new();
    let n = rng.next_u32() % 40;
    for _ in 0..n {
        // Values over many decades and both signs, with full 53-bit mantissas.
        let magnitude = 10f64.powi((rng.next_u32() % 40) as i32 - 20);
        let x = (rng.uniform::<f64>() - 0.5) * magnitude;
        accumulator.push(x);
    }
    accumulator
}

fn json<T: serde::Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    serde_json::from_str(&serde_json::to_string(value).expect("serializes")).expect("deserializes")
}

fn cbor<T: serde::Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    let mut bytes = Vec::new();
    ciborium::into_writer(value, &mut bytes).expect("serializes");
    ciborium::from_reader(bytes.as_slice()).expect("deserializes")
}

fn bits(e: &Estimate) -> (u64, u64, u64, u64, u64) {
    (
        e.value.to_bits(),
        e.variance_of_mean.to_bits(),
        e.samples,
        e.degrees_of_freedom,
        e.non_finite,
    )
}

#[test]
fn random_accumulators_round_trip_exactly() {
    let mut rng = Pcg32::new(2026, 18);
    for _ in 0..2000 {
        let accumulator = random_accumulator(&mut rng);
        for back in [json(&accumulator), cbor(&accumulator)] {
            // Debug shows every field in shortest round-trip form: equal text, equal bits.
            assert_eq!(format!("{back:?}"), format!("{accumulator:?}"));
            assert_eq!(bits(&back.to_estimate()), bits(&accumulator.to_estimate()));
        }
    }
}

#[test]
fn empty_and_single_sample_states_round_trip() {
    let empty = Accumulator::new();
    let mut one = Accumulator::new();
    one.push(0.1);
    let mut with_nan = Accumulator::new();
    with_nan.push(f64::NAN);
    with_nan.push(f64::INFINITY);
    for accumulator in [empty, one, with_nan] {
        for back in [json(&accumulator), cbor(&accumulator)] {
            assert_eq!(format!("{back:?}"), format!("{accumulator:?}"));
        }
        let estimate = accumulator.to_estimate();
        // n < 2: the variance is +∞, which JSON numbers cannot carry.
        assert!(estimate.variance_of_mean.is_infinite() || estimate.samples >= 2);
        for back in [json(&estimate), cbor(&estimate)] {
            assert_eq!(bits(&back), bits(&estimate));
        }
    }
}

#[test]
fn plain_numbers_are_still_read() {
    let text = r#"{"value":1.5,"variance_of_mean":"inf","samples":1,"degrees_of_freedom":0,"non_finite":0}"#;
    let estimate: Estimate = serde_json::from_str(text).expect("numbers and strings both read");
    assert_eq!(
        (estimate.value, estimate.variance_of_mean),
        (1.5, f64::INFINITY)
    );
    assert!(serde_json::from_str::<Estimate>(&text.replace("\"inf\"", "\"wide\"")).is_err());
}
