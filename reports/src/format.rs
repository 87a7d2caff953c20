//! Number formatting for tables and labels: fixed digits, so that the same numbers always give
//! the same text (the report must be byte-identical for the same input).

/// `x` with `significant` digits in scientific notation, e.g. `1.976e-1`; `—` if not finite.
pub fn sci(x: f64, significant: usize) -> String {
    if x.is_finite() {
        format!("{:.*e}", significant.max(1) - 1, x)
    } else {
        "—".into()
    }
}

/// `x` with `decimals` digits after the point; `—` if not finite.
pub fn fixed(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        // Avoid "-0.00" for tiny negative values.
        let s = format!("{x:.decimals$}");
        if s.trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            s.trim_start_matches('-').to_string()
        } else {
            s
        }
    } else {
        "—".into()
    }
}

/// A ratio as a signed percentage with `decimals` digits, e.g. `+1.25 %`.
pub fn signed_percent(ratio: f64, decimals: usize) -> String {
    if ratio.is_finite() {
        let s = fixed(100.0 * ratio, decimals);
        if s.starts_with('-') || s.trim_matches(|c| c == '0' || c == '.').is_empty() {
            format!("{s} %")
        } else {
            format!("+{s} %")
        }
    } else {
        "—".into()
    }
}

/// A list of frequencies in Hz with two decimals, e.g. `1.42, 2.10`; `none` if empty.
pub fn hz_list(values: &[f64]) -> String {
    if values.is_empty() {
        "none".into()
    } else {
        values
            .iter()
            .map(|v| fixed(*v, 2))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats() {
        assert_eq!(sci(0.19761, 4), "1.976e-1");
        assert_eq!(sci(f64::NAN, 4), "—");
        assert_eq!(fixed(-0.0001, 2), "0.00");
        assert_eq!(fixed(2.345, 1), "2.3");
        assert_eq!(signed_percent(0.0125, 2), "+1.25 %");
        assert_eq!(signed_percent(-0.5, 1), "-50.0 %");
        assert_eq!(signed_percent(0.0, 1), "0.0 %");
        assert_eq!(hz_list(&[1.4203, 2.1]), "1.42, 2.10");
    }
}
