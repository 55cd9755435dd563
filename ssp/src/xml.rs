//! Writing and reading the XML of the SSP types with quick-xml's serde support.

use serde::de::DeserializeOwned;
use serde::Serialize;
use std::fmt;

/// A document that could not be read, with the file named.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct XmlError(pub String);

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for XmlError {}

/// The document with its XML declaration, indented by two spaces.
pub(crate) fn write<T: Serialize>(root: &T) -> String {
    model_description::xml::document(root, "the SSP types")
}

/// Reads a document; `what` names it in the error.
pub(crate) fn read<T: DeserializeOwned>(text: &str, what: &str) -> Result<T, XmlError> {
    quick_xml::de::from_str(text).map_err(|e| XmlError(format!("{what}: {e}")))
}

/// `xs:double` as XML Schema spells it: `INF`, `-INF`, `NaN` for the
/// non-finite values (Rust's own `inf` is not valid), shortest round-trip
/// digits otherwise.
pub(crate) mod xsd_double {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        if x.is_nan() {
            s.serialize_str("NaN")
        } else if x.is_infinite() {
            s.serialize_str(if *x > 0.0 { "INF" } else { "-INF" })
        } else {
            s.serialize_str(&format!("{x:?}"))
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        let text = String::deserialize(d)?;
        match text.trim() {
            "INF" | "+INF" => Ok(f64::INFINITY),
            "-INF" => Ok(f64::NEG_INFINITY),
            "NaN" => Ok(f64::NAN),
            t => t
                .parse()
                .map_err(|e| serde::de::Error::custom(format!("{t:?} is not an xs:double: {e}"))),
        }
    }
}
