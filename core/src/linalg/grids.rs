//! Evenly spaced grids, linear and logarithmic, end points included.

/// `n` evenly spaced values from `start` to `end` inclusive: x_i = start + (end − start) i/(n − 1).
pub fn linspace(start: f64, end: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![start],
        _ => (0..n)
            .map(|i| start + (end - start) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// `n` logarithmically spaced values from `start` to `end` inclusive (both > 0):
/// x_i = start (end/start)^(i/(n − 1)).
pub fn logspace(start: f64, end: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![start],
        _ => (0..n)
            .map(|i| start * (end / start).powf(i as f64 / (n - 1) as f64))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_include_their_end_points() {
        assert_eq!(linspace(1.0, 3.0, 3), vec![1.0, 2.0, 3.0]);
        assert!(linspace(0.0, 1.0, 0).is_empty());
        assert_eq!(linspace(5.0, 9.0, 1), vec![5.0]);
        let g = logspace(0.1, 1000.0, 5);
        for (got, want) in g.iter().zip([0.1, 1.0, 10.0, 100.0, 1000.0]) {
            assert!((got / want - 1.0).abs() < 1e-14, "{got} vs {want}");
        }
    }
}
