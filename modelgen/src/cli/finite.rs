//! The CLI's rule for numbers: every number a flag gives is finite and within
//! ±[`MAX_MAGNITUDE`] (the layout's own bound), and no command prints or writes
//! JSON with a non-finite number. serde_json turns NaN and ±inf into `null`,
//! so a `null` where a number belongs is found and reported, with its key
//! path, instead of being written.

use super::Failure;
use modelgen::layout::MAX_MAGNITUDE;
use serde_json::Value;

/// The comma-separated numbers of `--flag`, each finite and within
/// ±[`MAX_MAGNITUDE`], exactly `count` of them (`what` says what they are:
/// "coordinates", "force components", …).
pub(crate) fn numbers(flag: &str, text: &str, count: usize, what: &str) -> Result<Vec<f64>, Failure> {
    let values: Vec<f64> = text.split(',').map(|s| number(flag, s)).collect::<Result<_, _>>()?;
    if values.len() != count {
        let s = if count == 1 { "" } else { "s" };
        return Err(Failure(format!(
            "error: --{flag} `{text}`: expected {count} comma-separated value{s} ({what}), found {}",
            values.len()
        )));
    }
    Ok(values)
}

/// One number of `--flag`: finite and within ±[`MAX_MAGNITUDE`].
pub(crate) fn number(flag: &str, text: &str) -> Result<f64, Failure> {
    let t = text.trim();
    let v: f64 = t.parse().map_err(|_| Failure(format!("error: --{flag}: `{t}` is not a number")))?;
    if v.is_finite() && v.abs() <= MAX_MAGNITUDE {
        Ok(v)
    } else {
        Err(Failure(format!(
            "error: --{flag}: `{t}` is not a finite number within ±{MAX_MAGNITUDE:e}\n  hint: lengths are in metres, angles in radians, forces in newtons"
        )))
    }
}

/// The key path of the first `null` in `value` (a number that was not finite).
pub(crate) fn first_null(value: &Value) -> Option<String> {
    match value {
        Value::Null => Some(String::new()),
        Value::Array(items) => items.iter().enumerate().find_map(|(i, v)| first_null(v).map(|p| format!("[{i}]{p}"))),
        Value::Object(map) => map.iter().find_map(|(k, v)| first_null(v).map(|p| format!(".{k}{p}"))),
        _ => None,
    }
}

/// `value` as pretty JSON, or an error naming the first non-finite number
/// (`cause`: the inputs it came from).
pub(crate) fn json_text(value: &Value, cause: &str) -> Result<String, Failure> {
    match first_null(value) {
        None => Ok(serde_json::to_string_pretty(value).expect("JSON of finite numbers")),
        Some(path) => Err(Failure(format!(
            "error: `{}` is not finite (NaN or infinite)\n  hint: {cause}",
            path.trim_start_matches('.')
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn every_non_finite_number_is_found_with_its_path() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let v = json!({"a": [1.0, {"b": [2.0, bad]}], "c": 3.0});
            assert_eq!(first_null(&v).as_deref(), Some(".a[1].b[1]"));
            assert!(json_text(&v, "x").is_err());
        }
        assert_eq!(first_null(&json!({"a": [1.0, "text", true], "b": {}})), None);
    }

    #[test]
    fn flag_numbers_are_finite_bounded_and_counted() {
        assert_eq!(numbers("q", "1, -2.5,3e2", 3, "coordinates").ok(), Some(vec![1.0, -2.5, 300.0]));
        for bad in ["nan", "NaN", "inf", "-inf", "infinity", "1e308", "1e10", "-1e9.5", "", "1,,2", "0x10", "1_0"] {
            assert!(numbers("q", bad, 1, "coordinates").is_err(), "{bad}");
        }
        let err = numbers("param", "1,2", 1, "the parameter's value").err().unwrap().0;
        assert!(err.contains("expected 1 comma-separated value (the parameter's value), found 2"), "{err}");
        let err = numbers("force", "1,2", 3, "force components fx,fy,fz [N]").err().unwrap().0;
        assert!(err.contains("expected 3 comma-separated values (force components"), "{err}");
    }
}
