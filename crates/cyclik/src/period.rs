//! The period of a problem: seconds, or `auto`, the least period that meets
//! the joints' velocity and acceleration limits.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The period T: given in seconds, or `"auto"`: the command solves first at
/// T = 1, then at that motion's least period within the joints' limits
/// ([`crate::min_period`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Period {
    /// T in seconds
    Seconds(f64),
    /// the least period that meets the limits
    Auto,
}

impl Period {
    /// T in seconds; `auto` is solved first at T = 1.
    pub fn seconds(self) -> f64 {
        match self {
            Period::Seconds(t) => t,
            Period::Auto => 1.0,
        }
    }
}

impl From<f64> for Period {
    fn from(t: f64) -> Self {
        Period::Seconds(t)
    }
}

impl std::str::FromStr for Period {
    type Err = String;
    /// A number of seconds, or `auto`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.trim() == "auto" {
            return Ok(Period::Auto);
        }
        s.trim()
            .parse::<f64>()
            .map(Period::Seconds)
            .map_err(|_| format!("'{s}' is not a period: give seconds (a number) or auto"))
    }
}

impl Serialize for Period {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Period::Seconds(t) => s.serialize_f64(*t),
            Period::Auto => s.serialize_str("auto"),
        }
    }
}

impl<'de> Deserialize<'de> for Period {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl serde::de::Visitor<'_> for Visit {
            type Value = Period;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a period in seconds or \"auto\"")
            }
            fn visit_f64<E>(self, v: f64) -> Result<Period, E> {
                Ok(Period::Seconds(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Period, E> {
                Ok(Period::Seconds(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Period, E> {
                Ok(Period::Seconds(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Period, E> {
                v.parse().map_err(E::custom)
            }
        }
        d.deserialize_any(Visit)
    }
}
