//! `Mat3::nearest_rotation` against an independent SVD (nalgebra): for `M = U Σ Vᵀ` with
//! det M > 0 the nearest rotation is `U Vᵀ`. Gram–Schmidt (`orthonormalize`) is shown to differ.

use proptest::prelude::*;
use rotmath::{Mat3, RotError};

fn svd_rotation(m: &Mat3<f64>) -> Mat3<f64> {
    let rows = m.to_rows();
    let n = nalgebra::Matrix3::from_fn(|r, c| rows[r][c]);
    let svd = n.svd(true, true);
    let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    let r = u * v_t;
    Mat3::from_rows([
        [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
        [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
        [r[(2, 0)], r[(2, 1)], r[(2, 2)]],
    ])
}

proptest! {
    #[test]
    fn agrees_with_the_svd_for_any_matrix_with_positive_determinant(
        v in prop::array::uniform9(-2.0f64..2.0)
    ) {
        let m = Mat3::from_rows([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
        prop_assume!(m.determinant() > 0.05);
        let r = m.nearest_rotation().unwrap();
        let want = svd_rotation(&m);
        prop_assert!(r.max_abs_diff(&want) < 1e-9, "{:?} vs {:?}", r, want);
        prop_assert!(r.orthonormality_error() < 1e-12);
        prop_assert!((r.determinant() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn a_rotation_is_its_own_nearest_rotation() {
    let r = Mat3::from(glam::DMat3::from_rotation_x(0.7) * glam::DMat3::from_rotation_z(-1.1));
    assert!(r.nearest_rotation().unwrap().max_abs_diff(&r) < 1e-14);
}

#[test]
fn gram_schmidt_is_not_the_nearest_rotation() {
    // A shear: Gram–Schmidt keeps x = (1, 0, 0) and so leaves the matrix unrotated about z,
    // while the nearest rotation splits the difference between the two columns.
    let m = Mat3::from_rows([[1.0, 0.3, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let gs = m.orthonormalize().unwrap();
    let nearest = m.nearest_rotation().unwrap();
    assert!(gs.max_abs_diff(&Mat3::IDENTITY) < 1e-15);
    assert!(nearest.max_abs_diff(&svd_rotation(&m)) < 1e-12);
    // Frobenius distance to M: the polar factor is strictly closer.
    let dist = |a: &Mat3<f64>| {
        let (ra, rm) = (a.to_rows(), m.to_rows());
        (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (ra[i][j] - rm[i][j]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    assert!(dist(&nearest) < dist(&gs) - 1e-3);
}

#[test]
fn reflections_singular_and_non_finite_matrices_are_refused() {
    let mirror = Mat3::from_rows([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!(matches!(
        mirror.nearest_rotation(),
        Err(RotError::NotProperRotation { .. })
    ));
    let flat = Mat3::from_rows([[1.0, 2.0, 0.0], [2.0, 4.0, 0.0], [0.0, 0.0, 1.0]]);
    assert_eq!(flat.nearest_rotation(), Err(RotError::SingularMatrix));
    let nan = Mat3::from_rows([[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!(matches!(
        nan.nearest_rotation(),
        Err(RotError::NonFinite { .. })
    ));
}
