//! `From` conversions to and from [glam](https://docs.rs/glam) types, so the app and the renderer
//! can hand rotmath values to the GPU side and back. Component order is preserved exactly
//! (glam stores quaternions as x, y, z, w; rotmath as w, x, y, z — the fields are matched by
//! name), and both crates store matrices by columns.

use crate::mat::Mat3;
use crate::quat::Quat;
use crate::vec::Vec3;

macro_rules! interop {
    ($s:ty, $gv:ty, $gq:ty, $gm:ty) => {
        impl From<Vec3<$s>> for $gv {
            #[inline]
            fn from(v: Vec3<$s>) -> Self {
                <$gv>::new(v.x, v.y, v.z)
            }
        }
        impl From<$gv> for Vec3<$s> {
            #[inline]
            fn from(v: $gv) -> Self {
                Vec3::new(v.x, v.y, v.z)
            }
        }
        impl From<Quat<$s>> for $gq {
            #[inline]
            fn from(q: Quat<$s>) -> Self {
                <$gq>::from_xyzw(q.x, q.y, q.z, q.w)
            }
        }
        impl From<$gq> for Quat<$s> {
            #[inline]
            fn from(q: $gq) -> Self {
                Quat::new(q.w, q.x, q.y, q.z)
            }
        }
        impl From<Mat3<$s>> for $gm {
            #[inline]
            fn from(m: Mat3<$s>) -> Self {
                <$gm>::from_cols(m.x_axis.into(), m.y_axis.into(), m.z_axis.into())
            }
        }
        impl From<$gm> for Mat3<$s> {
            #[inline]
            fn from(m: $gm) -> Self {
                Mat3::from_cols(m.x_axis.into(), m.y_axis.into(), m.z_axis.into())
            }
        }
    };
}

interop!(f32, glam::Vec3, glam::Quat, glam::Mat3);
interop!(f64, glam::DVec3, glam::DQuat, glam::DMat3);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_keep_every_component() {
        let q = Quat::new(0.1_f32, 0.2, 0.3, 0.4);
        let g: glam::Quat = q.into();
        assert_eq!((g.w, g.x, g.y, g.z), (0.1, 0.2, 0.3, 0.4));
        assert_eq!(Quat::from(g), q);
        let m = Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0_f64]]);
        let gm: glam::DMat3 = m.into();
        assert_eq!(gm.row(0), glam::DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(Mat3::from(gm), m);
        let v = Vec3::new(1.0_f64, -2.0, 3.5);
        assert_eq!(Vec3::from(glam::DVec3::from(v)), v);
        let mf: glam::Mat3 = Mat3::<f32>::from_rotation_x(0.5).into();
        assert_eq!(Mat3::from(mf), Mat3::<f32>::from_rotation_x(0.5));
        let vf: glam::Vec3 = Vec3::new(1.0_f32, 2.0, 3.0).into();
        assert_eq!(Vec3::from(vf), Vec3::new(1.0, 2.0, 3.0));
        let dq: glam::DQuat = Quat::new(1.0, 0.0, 0.0, 0.0).into();
        assert_eq!(Quat::from(dq), Quat::<f64>::IDENTITY);
    }
}
