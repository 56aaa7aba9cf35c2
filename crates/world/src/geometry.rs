//! Small 2-D helpers in f64 used by validation, zones and metrics.

/// Distance from point `p` to the segment `a`–`b`.
pub fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (cx, cy) = (a[0] + t * dx, a[1] + t * dy);
    ((p[0] - cx).powi(2) + (p[1] - cy).powi(2)).sqrt()
}

/// Distance from point `p` to the rectangle whose centre line runs from `a` to `b`
/// with half thickness `half` (a wall's cuboid); 0 inside it.
pub fn point_rectangle_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2], half: f64) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = dx.hypot(dy);
    if len == 0.0 {
        return ((p[0] - a[0]).hypot(p[1] - a[1]) - half).max(0.0);
    }
    let (ux, uy) = (dx / len, dy / len);
    let (cx, cy) = (p[0] - (a[0] + b[0]) / 2.0, p[1] - (a[1] + b[1]) / 2.0);
    let along = (cx * ux + cy * uy).abs() - len / 2.0;
    let across = (cy * ux - cx * uy).abs() - half;
    along.max(0.0).hypot(across.max(0.0))
}

/// Wraps an angle to (-π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a.rem_euclid(two_pi);
    if r > std::f64::consts::PI {
        r -= two_pi;
    }
    r
}

/// Wraps an f32 angle to (-π, π].
pub fn wrap_angle_f32(a: f32) -> f32 {
    wrap_angle(a as f64) as f32
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn segment_distance_cases() {
        let (a, b) = ([0.0, 0.0], [2.0, 0.0]);
        assert!((point_segment_distance([1.0, 1.0], a, b) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([3.0, 0.0], a, b) - 1.0).abs() < 1e-12);
        assert!((point_segment_distance([-3.0, 4.0], a, b) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn rectangle_distance_cases() {
        let (a, b) = ([0.0, 0.0], [2.0, 0.0]);
        assert_eq!(point_rectangle_distance([1.0, 0.05], a, b, 0.1), 0.0);
        assert!((point_rectangle_distance([1.0, 1.0], a, b, 0.1) - 0.9).abs() < 1e-12);
        assert!((point_rectangle_distance([3.0, 0.0], a, b, 0.1) - 1.0).abs() < 1e-12);
        // Beyond a corner the distance is to the corner, not to a rounded cap.
        let d = point_rectangle_distance([2.3, 0.5], a, b, 0.1);
        assert!((d - 0.5).abs() < 1e-12, "{d}");
        let (c, e) = ([1.0, -1.0], [1.0, 1.0]);
        assert!((point_rectangle_distance([1.5, 0.0], c, e, 0.2) - 0.3).abs() < 1e-12);
    }

    #[test]
    fn wraps_angles() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-12);
        assert!((wrap_angle(-0.5 - 2.0 * PI) + 0.5).abs() < 1e-12);
    }
}
