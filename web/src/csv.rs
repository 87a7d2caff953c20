//! CSV of the PSDs: `frequency_hz` then one column per variable, named `key [psd unit]`.

use std::fmt::Write;

/// One column of the CSV: a variable's key, its PSD unit and its values on the grid.
pub struct Column<'a> {
    pub key: &'a str,
    pub unit: &'a str,
    pub values: &'a [f64],
}

/// The CSV text of `columns` on `frequency_hz`; each value is written with the shortest digits
/// that read back as the same f64.
pub fn psd_csv(frequency_hz: &[f64], columns: &[Column]) -> String {
    let mut out = String::from("frequency_hz");
    for c in columns {
        write!(out, ",{} [{}]", c.key, c.unit).expect("writing to a String");
    }
    out.push('\n');
    for (i, f) in frequency_hz.iter().enumerate() {
        write!(out, "{f:e}").expect("writing to a String");
        for c in columns {
            write!(out, ",{:e}", c.values[i]).expect("writing to a String");
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_rows() {
        let text = psd_csv(
            &[0.5, 1.0],
            &[
                Column {
                    key: "tractor_bounce_acc",
                    unit: "(m/s²)²/Hz",
                    values: &[1.0, 2.0],
                },
                Column {
                    key: "tractor_pitch_acc",
                    unit: "(rad/s²)²/Hz",
                    values: &[3.0, 4.0],
                },
            ],
        );
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "frequency_hz,tractor_bounce_acc [(m/s²)²/Hz],tractor_pitch_acc [(rad/s²)²/Hz]"
        );
        assert_eq!(lines.len(), 3);
        let row: Vec<f64> = lines[2].split(',').map(|v| v.parse().unwrap()).collect();
        assert_eq!(row, vec![1.0, 2.0, 4.0]);
    }
}
