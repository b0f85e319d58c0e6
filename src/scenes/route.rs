//! "Start here": the lecture as a route for a student who missed it. One stop per scene, in
//! lecture order: a paragraph that needs no slides and a task for each of the scene's steps
//! (one task where the scene has no steps). Tied to the registry by a test.

/// One stop of the route.
pub struct Stop {
    /// The scene's URL name.
    pub scene: &'static str,
    /// What the scene is about, in plain words (two or three sentences).
    pub intro: &'static str,
    /// A task per step of the scene (`Scene::steps`), or one for a scene without steps.
    pub tasks: &'static [&'static str],
}

/// The route, in lecture order.
pub static ROUTE: &[Stop] = &[
    Stop {
        scene: "representations",
        intro: "A rotation in 3-D has three degrees of freedom, yet we write it in several ways: a 3×3 \
                matrix (nine numbers tied by six rules), three Euler angles, an axis and an angle, or a \
                unit quaternion (four numbers). This scene shows one rotation in every form at once.",
        tasks: &["Type axis-angle:0,0,1,90 into the rotation field. Which entries of the matrix tell you \
                  that it turns about z?"],
    },
    Stop {
        scene: "matrix-drift",
        intro: "A rotation matrix must stay orthonormal: unit columns at right angles. Updating it a little \
                at a time (R += dt [ω]× R) slowly breaks that, faster in f32 than in f64, and the object \
                starts to shear and grow.",
        tasks: &[
            "Press Play and watch det R and ‖RᵀR − I‖ for f32 and f64: which drifts first, and how fast?",
            "Compare the four repairs of the drifted matrix: do they agree with each other, and with the \
             exact rotation?",
            "Move t: is the entry-by-entry mix of two rotation matrices still a rotation? Watch det.",
        ],
    },
    Stop {
        scene: "euler",
        intro: "Euler angles write a rotation as three turns about coordinate axes, in one of 24 orders. \
                The same orientation has more than one triple, and mixing the angles does not give the \
                shortest turn between two orientations.",
        tasks: &[
            "Two triples, one orientation: check that both send +x to the same place.",
            "Play both paths: they start and end alike. Why do they travel differently?",
        ],
    },
    Stop {
        scene: "gimbal",
        intro: "A gimbal is Euler angles made of metal: three rings, each turning about one axis inside \
                the next. When the middle angle reaches its singular value (90° for orders like xyz) the \
                outer and inner axes line up, and one way of turning is lost: gimbal lock.",
        tasks: &[
            "Drag each ring in turn: each one changes exactly one angle.",
            "30° from lock: turn the first ring, then the third. Do they still turn the object different \
             ways?",
            "5° from lock: how different are those two turns now?",
            "At lock: set θ2 = 90°, then turn θ1 and θ3. What do you notice?",
            "The ghosts, labelled θ3 + δ and θ1 − δ (θ1 + δ in orders whose lock takes the other sign: the \
             labels say which), are one orientation. Which way of turning can no ring give now?",
        ],
    },
    Stop {
        scene: "axis-angle",
        intro: "Any rotation is one turn by an angle θ about one axis n. Rodrigues' formula turns a vector r \
                in four steps: split r into the part along n and the part across it, turn the part across \
                by θ in its plane, and add the two back.",
        tasks: &[
            "Move r: its part along the axis, r_par, never changes under the rotation.",
            "r_perp = r − r_par lies in the plane across the axis: that is the part that turns.",
            "v = n × r is r_perp turned by 90°: with r_perp it spans the plane of the turn.",
            "Move θ: cos θ r_perp + sin θ v + r_par runs round a circle. Where is it at θ = 180°?",
            "Add two rotation vectors and compare with doing one rotation, then the other: the same?",
        ],
    },
    Stop {
        scene: "quaternion",
        intro: "A unit quaternion (cos θ/2, sin θ/2 n) is the rotation by θ about n. Multiplying quaternions \
                composes rotations, the order matters, and q and −q are the same rotation.",
        tasks: &[
            "X-roll of π: q = (0, 1, 0, 0). Why is w = 0?",
            "Y-roll of π: compare its quaternion with the x-roll's.",
            "Z-roll of π: which number moved?",
            "Ry(π) then Rz(π): the slide writes q1 q2, but applying q1 then q2 is q2 q1. How do they differ?",
            "Rz(π) then Ry(π): the other order. Is it the same rotation?",
            "X-roll twice: 360° gives q = −1. Is the object back where it started?",
        ],
    },
    Stop {
        scene: "hypersphere",
        intro: "Unit quaternions are the points of S³, a sphere one dimension up, in 4-D. To see it, we \
                project it into space, the way a circle is projected onto a line and a sphere onto a plane.",
        tasks: &[
            "Watch a point go round the circle and land on the line: the same rule brings S³ into space.",
            "Drag q: −q is always on the far side. Both are the same rotation.",
            "Each coloured circle holds the rotations that point the nose at its dot. Do two circles ever \
             meet?",
            "Play the 720° turn: where is q after 360°? After 720°?",
            "Multiply by q(t) from the left, then from the right: how do the points move each time?",
            "Drag the object, then its point on S³: q and −q move together.",
        ],
    },
    Stop {
        scene: "slerp",
        intro: "To turn smoothly from one orientation to another, slerp follows the great arc between \
                the two quaternions on S³ at constant speed; nlerp takes the straight chord and scales it \
                back to unit length, which runs faster in the middle.",
        tasks: &[
            "Move t and watch the ticks: equal steps along the arc. Switch to nlerp: where do they crowd?",
            "The orthographic picture drops w: the same arc seen flat.",
            "Tick Long way: slerp goes to −q1 instead and turns more than 180°.",
        ],
    },
    Stop {
        scene: "squad",
        intro: "Through more than two keys, slerp turns a corner at every key. Squad, the cubic rotation \
                spline and min-accel bend smoothly through the keys; the plots show angular speed and \
                acceleration.",
        tasks: &["Drag a key, or its time below, and compare the acceleration plots: which curve jumps at \
                  the keys?"],
    },
    Stop {
        scene: "paths",
        intro: "The lecture's figure: mixing Euler angles (black) against slerp (white) between the same \
                two orientations. The Euler path wanders off; the quaternion path is the shortest turn.",
        tasks: &["Play: how far apart are the two paths at the worst t?"],
    },
    Stop {
        scene: "arcball",
        intro: "Turning an object with the mouse: Shoemake's arcball maps a drag to twice the arc on a ball, \
                so a closed loop of the pointer brings the object back; the gltb.c trackball does not.",
        tasks: &["Run the closed loop: which trackball comes back to where it started?"],
    },
];

/// The stop of scene `name`.
pub fn stop(name: &str) -> Option<&'static Stop> {
    ROUTE.iter().find(|s| s.scene == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_route_visits_every_scene_in_lecture_order_with_a_task_per_step() {
        let names: Vec<&str> = crate::scenes::names().collect();
        let route: Vec<&str> = ROUTE.iter().map(|s| s.scene).collect();
        assert_eq!(route, names, "the route and the registry disagree");
        for (stop, e) in ROUTE.iter().zip(crate::scenes::REGISTRY) {
            let steps = (e.make)().steps().len();
            assert_eq!(stop.tasks.len(), steps.max(1), "{}: {} tasks for {steps} steps", stop.scene, stop.tasks.len());
            assert!(stop.intro.len() > 80 && stop.tasks.iter().all(|t| t.ends_with(['?', '.'])), "{}", stop.scene);
        }
    }
}
