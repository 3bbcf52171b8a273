//! Spatial (6D) vectors in Featherstone's convention ("Rigid Body Dynamics
//! Algorithms", 2008, ch. 2): a motion `[w; v]` (angular first), a force
//! `[n; f]`, each in the coordinates of one frame. Sines and cosines come
//! from the `libm` crate, not the platform's C library, so that every
//! platform computes the same bits (as the controller does).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

pub type Vector6 = SVector<f64, 6>;
pub type Matrix6 = SMatrix<f64, 6, 6>;

fn top(v: &Vector6) -> Vector3<f64> {
    v.fixed_rows::<3>(0).into_owned()
}

fn bottom(v: &Vector6) -> Vector3<f64> {
    v.fixed_rows::<3>(3).into_owned()
}

fn stack(a: Vector3<f64>, b: Vector3<f64>) -> Vector6 {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// The Plücker transform from frame A to frame B, for B at `r` (in A's
/// coordinates) with `e` rotating A's coordinates into B's (`e = R^T` for B's
/// orientation `R` in A): `X = [[E, 0], [-E r~, E]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    pub e: Matrix3<f64>,
    pub r: Vector3<f64>,
}

impl Transform {
    pub fn identity() -> Self {
        Self {
            e: Matrix3::identity(),
            r: Vector3::zeros(),
        }
    }

    /// To a frame B with orientation `rotation` and origin `position` in A.
    pub fn to_frame(rotation: Matrix3<f64>, position: Vector3<f64>) -> Self {
        Self {
            e: rotation.transpose(),
            r: position,
        }
    }

    /// A rotation by `q` about A's z axis (a revolute joint's motion).
    pub fn rot_z(q: f64) -> Self {
        let (s, c) = libm::sincos(q);
        Self {
            e: Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0),
            r: Vector3::zeros(),
        }
    }

    /// `rot_z(q).after(first)`, without the products by the rotation's
    /// zeros and one (the same numbers: those products add nothing).
    pub fn rot_z_after(q: f64, first: &Transform) -> Transform {
        let (s, c) = libm::sincos(q);
        let f = &first.e;
        Transform {
            e: Matrix3::from_fn(|i, j| match i {
                0 => c * f[(0, j)] + s * f[(1, j)],
                1 => -s * f[(0, j)] + c * f[(1, j)],
                _ => f[(2, j)],
            }),
            r: first.r,
        }
    }

    /// `self` after `first`: from `first`'s source frame to `self`'s target.
    pub fn after(&self, first: &Transform) -> Transform {
        Transform {
            e: self.e * first.e,
            r: first.r + first.e.transpose() * self.r,
        }
    }

    /// A motion in A's coordinates, in B's.
    pub fn motion(&self, v: &Vector6) -> Vector6 {
        let w = top(v);
        stack(self.e * w, self.e * (bottom(v) - self.r.cross(&w)))
    }

    /// A force in B's coordinates, in A's (`X^T f`).
    pub fn force_back(&self, f: &Vector6) -> Vector6 {
        let n = self.e.transpose() * top(f);
        let f = self.e.transpose() * bottom(f);
        stack(n + self.r.cross(&f), f)
    }

    /// The 6 x 6 motion transform.
    pub fn matrix(&self) -> Matrix6 {
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.e);
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.e);
        x.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-self.e * self.r.cross_matrix()));
        x
    }
}

/// `v x m`, the motion cross product: `[w x m_w; w x m_v + v x m_w]`.
pub fn cross_motion(v: &Vector6, m: &Vector6) -> Vector6 {
    let (w, lin) = (top(v), bottom(v));
    let (mw, mv) = (top(m), bottom(m));
    stack(w.cross(&mw), w.cross(&mv) + lin.cross(&mw))
}

/// `v x* f`, the force cross product: `[w x n + v x f; w x f]`.
pub fn cross_force(v: &Vector6, f: &Vector6) -> Vector6 {
    let (w, lin) = (top(v), bottom(v));
    let (n, fl) = (top(f), bottom(f));
    stack(w.cross(&n) + lin.cross(&fl), w.cross(&fl))
}

/// The matrix of `v -> v x* f` for a fixed force `f`: `[[-n~, -f~], [-f~,
/// 0]]`, skew-symmetric.
pub fn force_cross_bar(f: &Vector6) -> Matrix6 {
    let n = top(f).cross_matrix();
    let fl = bottom(f).cross_matrix();
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-n));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-fl));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-fl));
    m
}

/// A rigid body's spatial inertia in a frame: mass `m`, centre of mass `c`
/// and rotational inertia `inertia_c` about it (in the frame's axes):
/// `[[I_c + m c~ c~^T, m c~], [m c~^T, m 1]]`.
pub fn inertia(m: f64, c: Vector3<f64>, inertia_c: Matrix3<f64>) -> Matrix6 {
    let cx = c.cross_matrix();
    let mut i = Matrix6::zeros();
    i.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(inertia_c + cx * cx.transpose() * m));
    i.fixed_view_mut::<3, 3>(0, 3).copy_from(&(cx * m));
    i.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(cx.transpose() * m));
    i.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(Matrix3::identity() * m));
    i
}

/// The spatial (or articulated, any symmetric) inertia `inertia_b` in B's
/// coordinates, in A's, for the transform `x` from A to B: `X^T I X`. By
/// blocks: with `I = [[A, B], [B^T, D]]` and each block rotated, `A' = E^T A
/// E` and so on, `X^T I X = [[A' - B' r~ + r~ B'^T - r~ D' r~, B' + r~ D'],
/// [B'^T - D' r~, D']]`.
pub fn inertia_back(x: &Transform, inertia_b: &Matrix6) -> Matrix6 {
    let block =
        |i: usize, j: usize| -> Matrix3<f64> { inertia_b.fixed_view::<3, 3>(i, j).into_owned() };
    let et = x.e.transpose();
    let a = et * block(0, 0) * x.e;
    let b = et * block(0, 3) * x.e;
    let d = et * block(3, 3) * x.e;
    let mut out = Matrix6::zeros();
    if x.r == Vector3::zeros() {
        // a pure rotation (two of the Panda's seven joints)
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&b.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&d);
        return out;
    }
    // with r~^T = -r~ and D' symmetric: r~ B'^T = -(B' r~)^T and r~ D' r~ =
    // (r~ D') r~, three products where the formula has five
    let rx = x.r.cross_matrix();
    let rx_d = rx * d;
    let b_rx = b * rx;
    let top_right = b + rx_d;
    let top_left = a - b_rx - b_rx.transpose() - rx_d * rx;
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&top_left);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&top_right);
    out.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&top_right.transpose());
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&d);
    out
}

/// The rotation of URDF's `rpy`: `Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rpy(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    let (sr, cr) = libm::sincos(roll);
    let (sp, cp) = libm::sincos(pitch);
    let (sy, cy) = libm::sincos(yaw);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
    let ry = Matrix3::new(cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp);
    let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
    rz * ry * rx
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v6(s: f64) -> Vector6 {
        Vector6::from_fn(|i, _| (s * (i as f64 + 1.0)).sin())
    }

    fn x() -> Transform {
        Transform::to_frame(rpy(0.3, -0.7, 1.1), Vector3::new(0.2, -0.1, 0.4))
    }

    #[test]
    fn the_transforms_agree_with_their_matrix() {
        let (x, v) = (x(), v6(0.7));
        assert!((x.motion(&v) - x.matrix() * v).amax() < 1e-15);
        // a force transforms by X^-T, so X^T takes it back
        assert!((x.force_back(&v) - x.matrix().transpose() * v).amax() < 1e-15);
        let y = Transform::rot_z(0.4);
        let yx = y.after(&x);
        assert_eq!(Transform::rot_z_after(0.4, &x), yx);
        assert!((yx.matrix() - y.matrix() * x.matrix()).amax() < 1e-15);
    }

    #[test]
    fn the_cross_products_are_duals() {
        let (v, m, f) = (v6(0.3), v6(1.3), v6(2.1));
        // (v x m) . f = -m . (v x* f)
        assert!((cross_motion(&v, &m).dot(&f) + m.dot(&cross_force(&v, &f))).abs() < 1e-15);
        let b = force_cross_bar(&f);
        assert!((b * v - cross_force(&v, &f)).amax() < 1e-15);
        assert!((b + b.transpose()).amax() == 0.0);
    }

    #[test]
    fn the_inertia_transform_by_blocks_is_x_transpose_i_x() {
        let i_b = inertia(
            2.0,
            Vector3::new(0.1, 0.0, -0.2),
            Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.0, 0.0, 0.0, 0.1),
        );
        // an articulated inertia: any symmetric matrix
        let art = i_b + Matrix6::from_fn(|i, j| ((i * 7 + j * 7) as f64).sin() * 0.1);
        let x = x();
        let m = x.matrix();
        for i in [i_b, art] {
            assert!((inertia_back(&x, &i) - m.transpose() * i * m).amax() < 1e-14);
        }
    }

    #[test]
    fn an_inertia_keeps_its_kinetic_energy_across_frames() {
        let i_b = inertia(
            2.0,
            Vector3::new(0.1, 0.0, -0.2),
            Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.0, 0.0, 0.0, 0.1),
        );
        let x = x();
        let v_a = v6(0.9);
        let v_b = x.motion(&v_a);
        let i_a = inertia_back(&x, &i_b);
        assert!((v_a.dot(&(i_a * v_a)) - v_b.dot(&(i_b * v_b))).abs() < 1e-14);
    }
}
