//! Golden renders of the `quaternion` scene (slides "Quaternion", "Quaternion Multiplication",
//! "Quaternion Example"): the product term by term, the matrix in both forms, the half-angle.

use crate::common::*;

#[test]
fn golden_quaternion_product_light() {
    // The slide's Ry(π) followed by Rz(π): q1 * q2 = (0, (1, 0, 0)), q2 * q1 = −that.
    check_golden("quaternion-product-light", "scene=quaternion&preset=y-then-z", 640, 360, false);
}

#[test]
fn golden_quaternion_matrix_dark() {
    check_golden(
        "quaternion-matrix-dark",
        "scene=quaternion&from=axis-angle:1,1,0,120&to=wxyz:-0.8,0.2,0.4,0.4&part=matrix",
        640,
        360,
        true,
    );
}

#[test]
fn golden_quaternion_iframe_size() {
    check_golden("quaternion-angle-400x300", "scene=quaternion&preset=x-twice&part=angle", 400, 300, false);
}

#[test]
fn every_preset_and_part_draws_something() {
    if no_gpu() {
        return;
    }
    for preset in ["x-roll", "y-roll", "z-roll", "y-then-z", "z-then-y", "x-twice"] {
        for part in ["product", "matrix", "angle"] {
            let px = render(&format!("scene=quaternion&preset={preset}&part={part}"), 320, 240, false);
            assert!(coverage(&px) > 0.05, "{preset} {part}: nearly blank");
        }
    }
}

/// Bad values show the defaults with a note: the same picture as the defaults but for the note.
#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for (hostile, fallback) in [
        ("scene=quaternion&preset=w-roll&part=nope", "scene=quaternion"),
        ("scene=quaternion&from=wxyz:0,0,0,0&to=xyzw:nan,1,0,0", "scene=quaternion"),
        // `keys` is not the quaternion scene's (a console warning only); the reflection is refused.
        ("scene=quaternion&keys=wxyz:1,0,0,0&from=matrix:1,0,0,0,1,0,0,0,-1", "scene=quaternion"),
        // Norm 1.4e-300 is below the zero-quaternion threshold (1e-12): refused, `from` kept.
        ("scene=quaternion&from=wxyz:-1,0,0,0&to=wxyz:1e-300,0,0,1e-300", "scene=quaternion&from=wxyz:-1,0,0,0"),
    ] {
        let notes = assert_renders_as(hostile, fallback, 400, 300);
        assert!(notes > 1000, "{hostile:?}: no note about the bad value ({notes} warning pixels)");
    }
}
