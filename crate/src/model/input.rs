//! Strict reading of parameters and settings from loosely typed input: JavaScript objects
//! through the bindings, JSON, or anything else serde can read.
//!
//! Every field is optional (a missing one takes the paper's default), but a field the engine
//! does not know is refused, naming it and, where one is close, the field that was meant: a
//! misspelt `lamda` would otherwise be ignored and the run made with λ = 100, a plausible wrong
//! answer. A value of the wrong type is refused naming its field (`mu must be a number, got
//! "abc"`). Ranges are checked afterwards by `validate`, as for values built in Rust.

use serde::de::{Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;

use super::error::Error;

/// A loosely typed value as it arrives from outside: the shapes JavaScript and JSON share.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    /// `null` or `undefined`.
    Null,
    /// A boolean.
    Bool(bool),
    /// A number (JavaScript has no other kind).
    Number(f64),
    /// A string.
    Text(String),
    /// An array, of this many elements (never a valid field value, so its contents are not kept).
    List(usize),
    /// An object: its fields in order.
    Object(Vec<(String, Input)>),
}

impl Input {
    /// The value as an error message shows it: strings quoted, numbers as they are.
    fn shown(&self) -> String {
        match self {
            Input::Null => "null".into(),
            Input::Bool(b) => b.to_string(),
            Input::Number(v) => v.to_string(),
            Input::Text(s) => format!("{s:?}"),
            Input::List(_) => "a list".into(),
            Input::Object(_) => "an object".into(),
        }
    }
}

impl<'de> Deserialize<'de> for Input {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(InputVisitor)
    }
}

struct InputVisitor;

impl<'de> Visitor<'de> for InputVisitor {
    type Value = Input;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a number, string, boolean, null or object")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Input, E> {
        Ok(Input::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Input, E> {
        Ok(Input::Number(v as f64))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Input, E> {
        Ok(Input::Number(v as f64))
    }
    fn visit_i128<E>(self, v: i128) -> Result<Input, E> {
        Ok(Input::Number(v as f64))
    }
    fn visit_u128<E>(self, v: u128) -> Result<Input, E> {
        Ok(Input::Number(v as f64))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Input, E> {
        Ok(Input::Number(v))
    }
    fn visit_str<E>(self, v: &str) -> Result<Input, E> {
        Ok(Input::Text(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> Result<Input, E> {
        Ok(Input::Text(v))
    }
    fn visit_unit<E>(self) -> Result<Input, E> {
        Ok(Input::Null)
    }
    fn visit_none<E>(self) -> Result<Input, E> {
        Ok(Input::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Input, D::Error> {
        Input::deserialize(d)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Input, A::Error> {
        let mut n = 0;
        while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            n += 1;
        }
        Ok(Input::List(n))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Input, A::Error> {
        let mut fields = Vec::new();
        while let Some((k, v)) = map.next_entry::<String, Input>()? {
            fields.push((k, v));
        }
        Ok(Input::Object(fields))
    }
}

/// The fields of one input object, checked against the names it may use.
pub(crate) struct Fields<'a> {
    entries: &'a [(String, Input)],
    prefix: &'static str,
}

/// Reads `input` as an object whose fields are all among `known`: `null` is an empty object,
/// any other non-object and any unknown field are refused. `prefix` is how the fields are named
/// in messages (`"initial."` for the initial conditions).
pub(crate) fn fields<'a>(
    input: &'a Input,
    context: &'static str,
    prefix: &'static str,
    known: &[&'static str],
) -> Result<Fields<'a>, Error> {
    let entries: &[(String, Input)] = match input {
        Input::Null => &[],
        Input::Object(entries) => entries,
        other => {
            return Err(Error::WrongType {
                field: format!("the {context}"),
                expected: "an object".into(),
                got: other.shown(),
            })
        }
    };
    for (name, _) in entries {
        if !known.contains(&name.as_str()) {
            return Err(Error::UnknownField {
                field: format!("{prefix}{name}"),
                context,
                suggestion: closest(name, known),
            });
        }
    }
    Ok(Fields { entries, prefix })
}

impl<'a> Fields<'a> {
    /// The value of field `name`, if given. Of a field given twice (possible in JSON), the last
    /// counts, as in JavaScript.
    pub(crate) fn get(&self, name: &str) -> Option<&'a Input> {
        self.entries
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v)
    }

    fn wrong(&self, name: &str, expected: impl Into<String>, got: &Input) -> Error {
        Error::WrongType {
            field: format!("{}{name}", self.prefix),
            expected: expected.into(),
            got: got.shown(),
        }
    }

    /// A number field: any number, NaN and infinities included (validation judges those).
    pub(crate) fn number(&self, name: &str) -> Result<Option<f64>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(Input::Number(v)) => Ok(Some(*v)),
            Some(other) => Err(self.wrong(name, "a number", other)),
        }
    }

    /// A field that is a number or `null` (for "automatic"); `Some(None)` is an explicit null.
    pub(crate) fn number_or_null(&self, name: &str) -> Result<Option<Option<f64>>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(Input::Null) => Ok(Some(None)),
            Some(Input::Number(v)) => Ok(Some(Some(*v))),
            Some(other) => Err(self.wrong(name, "a number or null", other)),
        }
    }

    /// A whole, non-negative number no larger than `max`, or `null` where `nullable`.
    pub(crate) fn whole(
        &self,
        name: &'static str,
        max: u64,
        nullable: bool,
    ) -> Result<Option<Option<u64>>, Error> {
        let expected = if nullable {
            "a whole number or null"
        } else {
            "a whole number"
        };
        match self.get(name) {
            None => Ok(None),
            Some(Input::Null) if nullable => Ok(Some(None)),
            Some(v @ Input::Number(x)) => {
                if x.fract() != 0.0 || *x < 0.0 || !x.is_finite() {
                    Err(self.wrong(name, expected, v))
                } else if *x > max as f64 {
                    Err(Error::TooLarge {
                        name,
                        value: *x,
                        max: max as f64,
                    })
                } else {
                    Ok(Some(Some(*x as u64)))
                }
            }
            Some(other) => Err(self.wrong(name, expected, other)),
        }
    }

    /// A boolean field.
    pub(crate) fn boolean(&self, name: &str) -> Result<Option<bool>, Error> {
        match self.get(name) {
            None => Ok(None),
            Some(Input::Bool(b)) => Ok(Some(*b)),
            Some(other) => Err(self.wrong(name, "true or false", other)),
        }
    }

    /// A field that names one of `choices`; returns its index.
    pub(crate) fn choice(&self, name: &str, choices: &[&str]) -> Result<Option<usize>, Error> {
        let expected = || {
            let quoted: Vec<String> = choices.iter().map(|c| format!("{c:?}")).collect();
            format!("one of {}", quoted.join(", "))
        };
        match self.get(name) {
            None => Ok(None),
            Some(v @ Input::Text(s)) => choices
                .iter()
                .position(|c| c == s)
                .map(Some)
                .ok_or_else(|| self.wrong(name, expected(), v)),
            Some(other) => Err(self.wrong(name, expected(), other)),
        }
    }
}

/// The known name closest to `name`: the same but for case, or within a small edit distance
/// (a third of the longer name, at least one, and less than the known name itself, so that no
/// one-letter name is suggested for an unrelated one-letter field).
fn closest(name: &str, known: &[&'static str]) -> Option<&'static str> {
    // ASCII case folding: the names are ASCII, and Unicode's tables would add 16 KB to the
    // .wasm for nothing.
    let lower = name.to_ascii_lowercase();
    if let Some(k) = known.iter().find(|k| k.eq_ignore_ascii_case(&lower)) {
        return Some(k);
    }
    known
        .iter()
        .map(|k| (edit_distance(&lower, k), *k))
        .filter(|&(d, k)| d <= (k.len().max(lower.len()) / 3).max(1) && d < k.len())
        .min_by_key(|&(d, _)| d)
        .map(|(_, k)| k)
}

/// The edit distance between two strings, by characters: insertions, deletions, substitutions
/// and swaps of neighbouring characters each count one (the optimal string alignment distance),
/// so that the commonest typos, a letter missing or two letters swapped, are one edit away.
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // d[i][j]: the distance between the first i characters of a and the first j of b.
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let substitution = d[i - 1][j - 1] + usize::from(a[i - 1] != b[j - 1]);
            let mut best = substitution.min(d[i - 1][j] + 1).min(d[i][j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn object(fields: &[(&str, Input)]) -> Input {
        Input::Object(
            fields
                .iter()
                .map(|(k, v)| (k.to_string(), v.clone()))
                .collect(),
        )
    }

    #[test]
    fn suggestions_catch_typos_and_case_but_not_unrelated_names() {
        let known = ["mu", "h1", "h2", "n1", "a", "f2", "lambda", "initial"];
        assert_eq!(closest("lamda", &known), Some("lambda"));
        assert_eq!(closest("Mu", &known), Some("mu"));
        assert_eq!(closest("LAMBDA", &known), Some("lambda"));
        assert_eq!(closest("inital", &known), Some("initial"));
        assert_eq!(closest("x", &known), None);
        assert_eq!(closest("omega", &known), None);
        assert_eq!(closest("method", &["model", "method"]), Some("method"));
        assert_eq!(closest("methd", &["model", "method"]), Some("method"));
        assert_eq!(closest("modle", &["model", "method"]), Some("model"));
    }

    #[test]
    fn edit_distance_counts_insertions_deletions_and_substitutions() {
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("lamda", "lambda"), 1);
        assert_eq!(edit_distance("same", "same"), 0);
        assert_eq!(edit_distance("modle", "model"), 1);
        assert_eq!(edit_distance("ab", "ba"), 1);
    }

    #[test]
    fn unknown_fields_are_named_with_their_path() {
        let input = object(&[("v3", Input::Number(1.0))]);
        let e = fields(
            &input,
            "initial conditions",
            "initial.",
            &["u1", "u2", "v1", "v2"],
        )
        .err()
        .unwrap();
        assert_eq!(
            e.to_string(),
            "unknown field \"initial.v3\" in the initial conditions (did you mean \"v1\"?)"
        );
    }

    #[test]
    fn wrong_types_name_the_field_and_show_the_value() {
        let input = object(&[
            ("mu", Input::Text("abc".into())),
            ("n", Input::Number(2.5)),
            ("b", Input::Number(1.0)),
            ("m", Input::Text("clutchh".into())),
        ]);
        let f = fields(&input, "settings", "", &["mu", "n", "b", "m"]).unwrap();
        assert_eq!(
            f.number("mu").unwrap_err().to_string(),
            "mu must be a number, got \"abc\""
        );
        assert_eq!(
            f.whole("n", 10, true).unwrap_err().to_string(),
            "n must be a whole number or null, got 2.5"
        );
        assert_eq!(
            f.boolean("b").unwrap_err().to_string(),
            "b must be true or false, got 1"
        );
        assert_eq!(
            f.choice("m", &["penalty", "clutch"])
                .unwrap_err()
                .to_string(),
            "m must be one of \"penalty\", \"clutch\", got \"clutchh\""
        );
        assert_eq!(f.number("absent").unwrap(), None);
    }

    #[test]
    fn null_is_an_empty_object_and_other_shapes_are_refused() {
        assert!(fields(&Input::Null, "parameters", "", &["mu"]).is_ok());
        let e = fields(&Input::Number(3.0), "parameters", "", &["mu"])
            .err()
            .unwrap();
        assert_eq!(e.to_string(), "the parameters must be an object, got 3");
    }

    #[test]
    fn json_reads_into_the_same_shapes() {
        let v: Input = serde_json::from_str(r#"{"a": [1, 2], "b": null, "c": 7}"#).unwrap();
        assert_eq!(
            v,
            object(&[
                ("a", Input::List(2)),
                ("b", Input::Null),
                ("c", Input::Number(7.0))
            ])
        );
    }
}
