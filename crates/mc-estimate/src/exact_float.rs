//! Serde for the f64 fields of accumulators and estimates, exact in every format: each value
//! is written as the shortest decimal string that reads back to the same bits ("0.1", "1e-300",
//! "inf", "-inf", "NaN") and read with Rust's correctly rounded parser. Plain numbers are
//! accepted on input too.
//!
//! Written as numbers, the values would not survive serde_json's default configuration (its
//! float parser is not correctly rounded: 1,443 of 2,000 random accumulators came back
//! changed), and an infinite variance would become `null`, which then fails to deserialize.

use core::fmt;

use serde::de::{self, Visitor};
use serde::{Deserializer, Serializer};

/// Writes `value` as its shortest round-trip decimal string.
pub fn serialize<S: Serializer>(value: &f64, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.collect_str(&format_args!("{value:?}"))
}

/// Reads a value written by [`serialize`], or a plain number.
pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<f64, D::Error> {
    deserializer.deserialize_any(ExactFloat)
}

struct ExactFloat;

impl Visitor<'_> for ExactFloat {
    type Value = f64;

    fn expecting(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str("a float as a decimal string (\"0.1\", \"inf\", \"NaN\") or a number")
    }

    fn visit_str<E: de::Error>(self, text: &str) -> Result<f64, E> {
        text.parse::<f64>()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(text), &self))
    }

    fn visit_f64<E: de::Error>(self, value: f64) -> Result<f64, E> {
        Ok(value)
    }

    fn visit_u64<E: de::Error>(self, value: u64) -> Result<f64, E> {
        Ok(value as f64)
    }

    fn visit_i64<E: de::Error>(self, value: i64) -> Result<f64, E> {
        Ok(value as f64)
    }
}
