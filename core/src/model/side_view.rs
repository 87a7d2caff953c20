//! Where the parts of a vehicle sit along it, for drawing its side view to scale (docs/model.md
//! §1): every distance is measured rearward from axle 1, in metres, from the positions of the
//! axles and the fifth wheel on their bodies (any layout, §1.6). Each drawn part also names the coordinates that move it, so
//! that a drawing of a mode shape or of a simulated ride needs no knowledge of the model: a
//! point of body b at distance x moves z_b + (x_cg − x) θ_b (a point ahead of the CG by a moves
//! z + a θ), and an axle moves u_i.

use serde::Serialize;

use crate::model::mechanics::BODY_DOF;
use crate::model::vehicle::{BodyKind, Vehicle};

/// A sprung body: its centre of gravity and its bounce and pitch coordinates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BodyView {
    /// `tractor` or `semitrailer`.
    pub name: &'static str,
    /// Distance of the CG behind axle 1, m.
    pub cg_x_m: f64,
    /// Index of the body's bounce coordinate (thesis order); pitch is the next one.
    pub bounce_coordinate: usize,
    pub pitch_coordinate: usize,
}

/// An axle: where it is, which body its suspension joins and its bounce coordinate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxleView {
    /// Distance behind axle 1, m (the wheel-to-wheel distance L_n of docs/model.md §3).
    pub x_m: f64,
    /// The axle's name in the vehicle file.
    pub name: String,
    /// Its load-sharing group.
    pub group: String,
    /// Index into [`SideView::bodies`].
    pub body: usize,
    /// Index of the axle's bounce coordinate.
    pub coordinate: usize,
}

/// The positions needed to draw a tractor-semitrailer to scale.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SideView {
    pub bodies: Vec<BodyView>,
    pub axles: Vec<AxleView>,
    /// The fifth wheel (coupling point of both bodies), m behind axle 1.
    pub fifth_wheel_x_m: f64,
}

/// The side view of `vehicle` (which should be validated).
pub fn side_view(vehicle: &Vehicle) -> SideView {
    let first = vehicle.axles.first().map_or(0.0, |a| a.x_m);
    let fw = &vehicle.fifth_wheel;
    let tractor_cg = first;
    let fifth_wheel = first - fw.x_on_tractor_m;
    let semitrailer_cg = fifth_wheel + fw.x_on_semitrailer_m;
    let bodies = vec![
        BodyView {
            name: "tractor",
            cg_x_m: tractor_cg,
            bounce_coordinate: 0,
            pitch_coordinate: 1,
        },
        BodyView {
            name: "semitrailer",
            cg_x_m: semitrailer_cg,
            bounce_coordinate: 2,
            pitch_coordinate: 3,
        },
    ];
    let axles = vehicle
        .wheel_distances_m()
        .iter()
        .zip(&vehicle.axles)
        .enumerate()
        .map(|(i, (&x_m, a))| AxleView {
            x_m,
            name: a.name.clone(),
            group: a.group.clone(),
            body: usize::from(a.body == BodyKind::Semitrailer),
            coordinate: BODY_DOF + i,
        })
        .collect();
    SideView {
        bodies,
        axles,
        fifth_wheel_x_m: fifth_wheel,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::mechanics::Mechanics;

    #[test]
    fn thesis_vehicle_positions() {
        let v = Vehicle::thesis_optimum();
        let view = side_view(&v);
        let x: Vec<f64> = view.axles.iter().map(|a| a.x_m).collect();
        assert_eq!(x, vec![0.0, 4.3, 6.0, 16.1, 17.3]);
        assert_eq!(view.bodies[0].cg_x_m, 1.5);
        assert_eq!(view.fifth_wheel_x_m, 4.5);
        assert_eq!(view.bodies[1].cg_x_m, 10.5);
        assert_eq!(
            view.axles.iter().map(|a| a.body).collect::<Vec<_>>(),
            [0, 0, 0, 1, 1]
        );
    }

    /// The thesis vehicle and the 3 + 3 layout with a third trailer axle.
    #[test]
    fn drawn_points_move_as_the_deflection_rows_say() {
        let thesis = Vehicle::thesis_optimum();
        let six = Vehicle::thesis_with_tridem();
        for v in [thesis, six] {
            drawn_points_of(&v);
        }
    }

    fn drawn_points_of(v: &Vehicle) {
        // The body point above each axle, moved by the drawing rule z + (x_cg − x) θ, minus the
        // axle's u, is the suspension deflection g_i·r of the mechanics.
        let mech = Mechanics::new(v);
        let dof = mech.dof();
        let view = side_view(v);
        let r: Vec<f64> = (0..dof)
            .map(|j| 0.01 * ((j * 7 % 5) as f64 - 2.0) + 0.001 * j as f64)
            .collect();
        for (i, axle) in view.axles.iter().enumerate() {
            let body = &view.bodies[axle.body];
            let point =
                r[body.bounce_coordinate] + (body.cg_x_m - axle.x_m) * r[body.pitch_coordinate];
            let drawn = point - r[axle.coordinate];
            let model: f64 = (0..dof).map(|j| mech.suspension_rows[i][j] * r[j]).sum();
            assert!(
                (drawn - model).abs() < 1e-15,
                "axle {}: {drawn} vs {model}",
                i + 1
            );
        }
        // The fifth wheel: tractor point minus semitrailer point is g_f·r.
        let at = |b: &BodyView| {
            r[b.bounce_coordinate] + (b.cg_x_m - view.fifth_wheel_x_m) * r[b.pitch_coordinate]
        };
        let drawn = at(&view.bodies[0]) - at(&view.bodies[1]);
        let model: f64 = (0..dof).map(|j| mech.fifth_wheel_row[j] * r[j]).sum();
        assert!((drawn - model).abs() < 1e-15);
    }
}
