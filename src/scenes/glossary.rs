//! The glossary: every term the scenes use, in two or three plain sentences. The app links a
//! term from the captions and titles it appears in ([`terms_in`]) and lists them all in help.

/// One entry.
pub struct Term {
    /// The term as the scenes write it.
    pub term: &'static str,
    /// Other spellings a text may use (matched case-insensitively, like the term).
    pub also: &'static [&'static str],
    pub text: &'static str,
}

/// Every term, alphabetically.
pub static TERMS: &[Term] = &[
    Term {
        term: "Angular velocity",
        also: &["ω", "angular speed"],
        text: "The axis an object is turning about right now, with the rate of turning (radians per unit \
               time) as its length. Its size is the angular speed the plots show.",
    },
    Term {
        term: "Arcball",
        also: &[],
        text: "Shoemake's virtual trackball: the pointer's positions map to points on a ball, and the \
               object turns by twice the arc between them. A closed loop of the pointer brings the object \
               back to where it started.",
    },
    Term {
        term: "Axis-angle",
        also: &["axis and angle", "axis, angle"],
        text: "A rotation written as a unit axis n and an angle θ about it (right-hand rule). Any rotation \
               can be written so (Euler's rotation theorem); θ and −θ about −n are the same rotation.",
    },
    Term {
        term: "Catmull–Rom",
        also: &["Catmull-Rom"],
        text: "A spline that passes through its keys, each piece shaped by the keys on either side. Its \
               rotation version chooses squad's control points so the turn flows through every key.",
    },
    Term {
        term: "Determinant",
        also: &["det"],
        text: "det R is how much a matrix scales volume. A rotation has det R = 1; a drifted matrix \
               drifts away from 1, so the object grows or shrinks.",
    },
    Term {
        term: "Double cover",
        also: &["−q"],
        text: "Every rotation has two unit quaternions, q and −q. S³ covers the rotations twice: turning \
               an object 360° takes its quaternion from q to −q, and 720° brings it back to q.",
    },
    Term {
        term: "Euler angles",
        also: &["Euler"],
        text: "Three angles for three turns about coordinate axes, in a chosen order such as xyz or zxz \
               (24 orders in all). Simple to read, but not unique, and they lock (gimbal lock).",
    },
    Term {
        term: "Extrinsic",
        also: &["intrinsic"],
        text: "Extrinsic Euler angles turn about the fixed world axes (written lowercase, xyz); intrinsic \
               ones about the object's own, moving axes (UPPERCASE, XYZ). Extrinsic xyz (a, b, c) is the \
               same rotation as intrinsic ZYX (c, b, a).",
    },
    Term {
        term: "Frobenius norm",
        also: &["‖RᵀR − I‖", "Frobenius"],
        text: "The square root of the sum of the squares of a matrix's entries. ‖RᵀR − I‖ in this norm \
               says how far R is from orthonormal: 0 for a true rotation.",
    },
    Term {
        term: "Gimbal lock",
        also: &["lock"],
        text: "When the middle Euler angle reaches its singular value, the first and third axes line up and \
               one degree of freedom is lost: no small change of the three angles turns the object about \
               the missing direction. It belongs to the angles, not the rotation: quaternions have no such \
               point.",
    },
    Term {
        term: "gltb",
        also: &["gltb.c"],
        text: "The trackball of SGI's GL demos (gltb.c): it maps the pointer onto a ball and turns by the arc \
               between two points. Unlike the arcball, a closed pointer loop does not bring the object back.",
    },
    Term {
        term: "Gram–Schmidt",
        also: &["Gram-Schmidt", "GS"],
        text: "Making columns orthonormal one after another: normalize the first, take its part out of \
               the second and normalize that, and so on. It keeps the first column's direction and bends \
               the others to fit.",
    },
    Term {
        term: "Great circle",
        also: &["great arc"],
        text: "A circle on a sphere whose centre is the sphere's centre: the shortest way between two of its \
               points runs along one. Slerp follows the great arc between two quaternions on S³.",
    },
    Term {
        term: "Hopf fibre",
        also: &["Hopf", "fibre", "fibres"],
        text: "The great circle of S³ holding every rotation that points one direction (here the nose) the \
               same way. These circles fill S³, one for each point of the ordinary sphere, and any two of \
               them are linked like rings of a chain.",
    },
    Term {
        term: "Lerp",
        also: &[],
        text: "Linear interpolation, (1 − t) a + t b. Of quaternions it leaves the unit sphere; of rotation \
               matrices it leaves the rotations (the mix shears and shrinks).",
    },
    Term {
        term: "Min-accel",
        also: &["least angular acceleration"],
        text: "The curve through the keys with the least total angular acceleration, ∫‖dω/dt‖² dt: the \
               smoothest turn through the keys a motor could follow. It is found by improving the cubic spline \
               until no small change lowers the total.",
    },
    Term {
        term: "Nlerp",
        also: &[],
        text: "Normalized lerp: mix two quaternions along the straight chord, then scale back to unit length. \
               It follows slerp's path but not at constant speed: fastest in the middle.",
    },
    Term {
        term: "Orthonormal",
        also: &["orthonormality"],
        text: "Columns of unit length at right angles to each other: RᵀR = I. A rotation matrix is \
               orthonormal with det R = +1.",
    },
    Term {
        term: "Polar decomposition",
        also: &["polar"],
        text: "Writing a matrix as a rotation times a symmetric stretch, M = R S. Its R is the rotation \
               nearest to M, the best repair of a drifted matrix.",
    },
    Term {
        term: "Quaternion",
        also: &["quaternions"],
        text: "Four numbers (w, x, y, z), written w + xi + yj + zk. The unit quaternion (cos θ/2, sin θ/2 n) \
               is the rotation by θ about the axis n, and multiplying quaternions composes rotations.",
    },
    Term {
        term: "Rodrigues' formula",
        also: &["Rodrigues"],
        text: "R r = cos θ r + sin θ (n × r) + (1 − cos θ)(n·r) n: the vector r turned by θ about the unit \
               axis n, built from the part of r along n and the part across it. The axis-angle scene builds it \
               in four steps.",
    },
    Term {
        term: "Rotation vector",
        also: &["rotvec"],
        text: "The axis scaled by the angle, θ n (radians): three numbers for a rotation. Adding two rotation \
               vectors is not doing one rotation and then the other.",
    },
    Term {
        term: "S³",
        also: &["hypersphere", "4-D sphere"],
        text: "The unit sphere of 4-D space: every (w, x, y, z) with w² + x² + y² + z² = 1. Its points are \
               the unit quaternions, so S³ is a map of all rotations (each one twice).",
    },
    Term {
        term: "σmin",
        also: &["smallest singular value", "freedom"],
        text: "The smallest singular value of the map from the three angle rates to the object's angular \
               velocity. It says how free the gimbal still is: 1 when it can turn any way, 0 at gimbal lock.",
    },
    Term {
        term: "Slerp",
        also: &[],
        text: "Spherical linear interpolation: from q0 to q1 along the great arc of S³ at constant angular \
               speed, the shortest smooth turn between two orientations. Equal steps of t give equal angles.",
    },
    Term {
        term: "Spline",
        also: &["rotation spline", "RotationSpline"],
        text: "A smooth curve through many keys. The cubic rotation spline here (scipy's RotationSpline) has \
               continuous angular speed and acceleration through every key.",
    },
    Term {
        term: "Squad",
        also: &[],
        text: "Spherical quadrangle interpolation: a smooth curve on S³ through many keys, each piece made \
               of three slerps with control points between the keys. Unlike slerp from key to key, it turns no \
               corner at a key.",
    },
    Term {
        term: "Stereographic projection",
        also: &["stereographic"],
        text: "Projecting a sphere from one of its points onto the flat space across it, which keeps circles \
               circles. S³ is projected from −1: the identity at the centre, 180° turns on the unit sphere, \
               −1 at infinity.",
    },
    Term {
        term: "Orthographic projection",
        also: &["orthographic", "drop w"],
        text: "Dropping one coordinate: here w, keeping (x, y, z). Simple and flat, but the two halves of S³ \
               (w > 0 and w < 0) land on top of each other.",
    },
    Term {
        term: "Tait–Bryan",
        also: &["Tait-Bryan", "proper Euler"],
        text: "Tait–Bryan orders turn about three different axes (xyz, zyx, …) and lock at a middle angle of \
               ±90°; proper Euler orders repeat the first axis (zxz, …) and lock at 0° or 180°. Both kinds \
               have 12 orders.",
    },
];

/// The entry for `term` (any of its spellings).
pub fn find(term: &str) -> Option<&'static Term> {
    let t = term.to_lowercase();
    TERMS.iter().find(|e| e.term.to_lowercase() == t || e.also.iter().any(|a| a.to_lowercase() == t))
}

/// The terms `text` mentions (by any spelling, as a whole word), in glossary order.
pub fn terms_in(text: &str) -> Vec<&'static Term> {
    let lower = text.to_lowercase();
    TERMS
        .iter()
        .filter(|e| std::iter::once(&e.term).chain(e.also).any(|s| mentions(&lower, &s.to_lowercase())))
        .collect()
}

/// Whether `text` holds `word` with no letter just before or after it.
fn mentions(text: &str, word: &str) -> bool {
    let is_letter = |c: Option<char>| c.is_some_and(char::is_alphanumeric);
    text.match_indices(word).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        !is_letter(before) && !is_letter(after)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_glossary_covers_the_terms_the_issue_names_and_the_captions_link_them() {
        for t in [
            "σmin",
            "Frobenius norm",
            "Hopf fibre",
            "double cover",
            "stereographic projection",
            "gltb",
            "Catmull–Rom",
            "slerp",
            "nlerp",
            "squad",
            "intrinsic",
            "extrinsic",
        ] {
            assert!(find(t).is_some(), "no glossary entry for {t}");
        }
        for t in TERMS {
            let sentences = t.text.matches(". ").count() + 1;
            assert!((2..=3).contains(&sentences), "{}: {sentences} sentences", t.term);
        }
        // Every scene's caption links at least one term.
        for e in crate::scenes::REGISTRY {
            assert!(!terms_in(e.info.caption).is_empty(), "{}: no glossary term in its caption", e.info.name);
        }
        let names: Vec<&str> =
            terms_in("Slerp follows the great arc; nlerp normalizes the chord.").iter().map(|t| t.term).collect();
        assert_eq!(names, ["Great circle", "Nlerp", "Slerp"]);
        assert!(terms_in("slerping").is_empty(), "a word inside another word is no mention");
    }
}
