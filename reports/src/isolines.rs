//! Contour lines of a function sampled on a rectangular grid, by marching squares: in each cell
//! the level crosses an edge where the corner values straddle it, at the linearly interpolated
//! point; a saddle cell (four crossings) is resolved by the mean of its corners.

/// Line segments where `z` equals `level`, with `z[i][j]` sampled at `(x[i], y[j])`.
pub fn isoline(x: &[f64], y: &[f64], z: &[Vec<f64>], level: f64) -> Vec<[(f64, f64); 2]> {
    let mut segments = Vec::new();
    let above = |v: f64| v >= level;
    let cross = |p: (f64, f64), q: (f64, f64), zp: f64, zq: f64| {
        let t = if zq != zp {
            (level - zp) / (zq - zp)
        } else {
            0.5
        };
        (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
    };
    for i in 0..x.len().saturating_sub(1) {
        for j in 0..y.len().saturating_sub(1) {
            let corners = [
                ((x[i], y[j]), z[i][j]),
                ((x[i + 1], y[j]), z[i + 1][j]),
                ((x[i + 1], y[j + 1]), z[i + 1][j + 1]),
                ((x[i], y[j + 1]), z[i][j + 1]),
            ];
            if corners.iter().any(|(_, v)| !v.is_finite()) {
                continue;
            }
            // Edges in order bottom, right, top, left: the crossing on each, if any.
            let edges: Vec<Option<(f64, f64)>> = (0..4)
                .map(|e| {
                    let (p, zp) = corners[e];
                    let (q, zq) = corners[(e + 1) % 4];
                    (above(zp) != above(zq)).then(|| cross(p, q, zp, zq))
                })
                .collect();
            let hits: Vec<(f64, f64)> = edges.iter().flatten().copied().collect();
            match hits.len() {
                2 => segments.push([hits[0], hits[1]]),
                4 => {
                    let mean = corners.iter().map(|(_, v)| v).sum::<f64>() / 4.0;
                    let e = |k: usize| edges[k].expect("a saddle crosses every edge");
                    if above(mean) == above(corners[0].1) {
                        segments.push([e(0), e(1)]);
                        segments.push([e(2), e(3)]);
                    } else {
                        segments.push([e(3), e(0)]);
                        segments.push([e(1), e(2)]);
                    }
                }
                _ => {}
            }
        }
    }
    segments
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The level set of z = x² + y² at r² is a circle: every segment end lies near radius r.
    #[test]
    fn circle() {
        let x: Vec<f64> = (0..41).map(|i| -2.0 + 0.1 * i as f64).collect();
        let z: Vec<Vec<f64>> = x
            .iter()
            .map(|a| x.iter().map(|b| a * a + b * b).collect())
            .collect();
        let segments = isoline(&x, &x, &z, 1.0);
        assert!(segments.len() > 30);
        for s in &segments {
            for (a, b) in s {
                assert!(((a * a + b * b).sqrt() - 1.0).abs() < 0.01);
            }
        }
    }
}
