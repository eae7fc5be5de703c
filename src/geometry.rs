//! Global frame and the fixed cylindrical directions used throughout.
//!
//! Axes follow ISO 8855 vehicle axes: `x` forward, `y` lateral (the wheel's spin axis, to the
//! left), `z` up. The circumferential angle `theta` is measured about `+y` from `+x`, so that
//! `theta = 90 deg` is the bottom of the tyre (the contact patch of a loaded tyre) and a wheel
//! rolling forward turns towards increasing `theta`:
//!
//! ```text
//!   e_r(theta)     = ( cos theta, 0, -sin theta)   radial            (paper: direction 3)
//!   e_theta(theta) = (-sin theta, 0, -cos theta)   circumferential   (paper: theta)
//!   e_y            = ( 0,         1,  0        )   axial / lateral   (paper: y)
//! ```
//!
//! `(e_r, e_theta, e_y)` is right-handed: `e_r x e_theta = e_y`.

pub mod cavity_section;

/// A point or vector in the global frame (m).
pub type Vec3 = [f64; 3];

/// Unit radial vector at angle `theta` (rad).
#[inline]
pub fn radial(theta: f64) -> Vec3 {
    [theta.cos(), 0.0, -theta.sin()]
}

/// Unit circumferential vector at angle `theta` (rad).
#[inline]
pub fn circumferential(theta: f64) -> Vec3 {
    [-theta.sin(), 0.0, -theta.cos()]
}

/// Unit axial vector (the spin axis).
pub const AXIAL: Vec3 = [0.0, 1.0, 0.0];

/// Point at radius `r`, angle `theta`, axial position `y`.
#[inline]
pub fn point(r: f64, theta: f64, y: f64) -> Vec3 {
    let e = radial(theta);
    [r * e[0], y, r * e[2]]
}

/// Circumferential angle of a point, in `[0, 2 pi)`.
#[inline]
pub fn theta_of(p: &Vec3) -> f64 {
    let t = (-p[2]).atan2(p[0]);
    if t < 0.0 {
        t + std::f64::consts::TAU
    } else {
        t
    }
}

/// Radius of a point about the spin axis.
#[inline]
pub fn radius_of(p: &Vec3) -> f64 {
    p[0].hypot(p[2])
}

/// `a - b`.
#[inline]
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The dot product `a . b`.
#[inline]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The cross product `a x b` (right-handed).
#[inline]
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The Euclidean length `|a|`.
#[inline]
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// The fixed cylindrical frame `[e_r, e_theta, e_y]` at the angle of point `p`.
pub fn cylindrical_frame(p: &Vec3) -> [Vec3; 3] {
    let t = theta_of(p);
    [radial(t), circumferential(t), AXIAL]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_is_right_handed_and_angle_round_trips() {
        for k in 0..16 {
            let t = k as f64 * 0.4;
            let c = cross(radial(t), circumferential(t));
            for i in 0..3 {
                assert!((c[i] - AXIAL[i]).abs() < 1e-15);
            }
            let p = point(0.3, t, 0.01);
            assert!((theta_of(&p) - t.rem_euclid(std::f64::consts::TAU)).abs() < 1e-12);
            assert!((radius_of(&p) - 0.3).abs() < 1e-15);
        }
        // theta = 90 deg is the bottom
        assert!((radial(std::f64::consts::FRAC_PI_2)[2] + 1.0).abs() < 1e-15);
    }
}
