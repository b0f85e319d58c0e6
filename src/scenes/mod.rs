//! Scenes, one file each, listed in lecture order by [`REGISTRY`]. A scene owns its state
//! (read from and written to the URL hash), its side panel and its 3-D view. A scene that
//! needs more than one sitting to read is a folder instead: `NAME/mod.rs` (info, keys, state,
//! steps), `NAME/panel.rs` (its controls), `NAME/view.rs` (what its views show).
//!
//! Adding a scene is one file (or folder) plus one registry line:
//! 1. `src/scenes/NAME.rs` with `pub static INFO: SceneInfo` — URL name, title, tab, slides,
//!    caption, `keys: state::names_of::<YourScene>` (the names come from its key table), its
//!    `route` stop (a paragraph and a task per step) and its `label_states` — and a
//!    `static KEYS: &[state::Key<YourScene>]` table that declares each URL key once: its name,
//!    how its value is read (with the shared readers in [`state`]: rotations, numbers in a
//!    range, flags, choices, sequences, methods) and how it is written (`None` leaves it out).
//!    `impl Lesson` names the two (`const INFO: &'static SceneInfo = &INFO;`, `fn keys`);
//!    reading and writing the URL state ([`SceneState`]) comes with it. Bad values are then
//!    reported the same way in every scene, and the tests check every key of every table.
//! 2. `impl Scene` for it: the panel (shared widgets from `ui::widgets`: sliders that are safe on
//!    touch, `t_and_play`, rotation readouts; plots and views from `ui`), the view (`ui::View`:
//!    draw data, labels through the label placer), and where the scene has them its steps,
//!    caption per part, essentials for embeds and `describe` for screen readers.
//! 3. One line `entry::<NAME::YourScene>()` in [`REGISTRY`] (and a `pub mod` line above it), in
//!    lecture order. The registry is the only list of scenes: the URL parser checks `scene=`
//!    against it ([`from_state`]), the route walks it ([`route::stops`]), the label tests render
//!    its `label_states`, `rotlab scenes [--json]` prints it (the web tests read it from
//!    `dist/scenes.json`, which `web/build.sh` writes from that), `rotlab scenes --write-docs` writes
//!    docs/scenes.md, the README's list and the fuzz dictionary's from it (a test,
//!    `tests/app/docs.rs`, fails while they are stale). Its exercises are in
//!    `src/exercise/NAME.rs` (listed in that layer, below this one: a test here holds them to the
//!    registry's order), its golden images in `tests/scenes/NAME.rs`. Math it needs lives in
//!    `crate::math`, with its tests there; the scene file keeps only its lesson.

use crate::render::Camera;
use crate::spec::hash::{DEFAULT_SCENE, HashState, HashValueError};
pub use crate::ui::viewport::Framing;
use crate::ui::viewport::ViewCameras;
use crate::ui::{Theme, View};

pub mod deck;
pub mod glossary;
pub mod route;
pub mod state;
#[cfg(test)]
pub mod testing;

// One line per scene file (helpers add theirs at their marker).
pub mod arcball;
pub mod axis_angle;
pub mod euler;
pub mod gimbal;
pub mod hypersphere;
pub mod matrix_drift;
pub mod paths;
pub mod quaternion;
pub mod representations;
pub mod slerp;
pub mod squad;

/// What a scene's view gets from the app each frame.
pub struct SceneCx<'a> {
    pub theme: Theme,
    /// The user's orbit and zoom over this scene's views (kept by the app per scene).
    pub cameras: &'a mut ViewCameras,
    /// Seconds since the app started (for animation).
    pub time: f64,
}

impl SceneCx<'_> {
    /// Whether pointer input may move things (false in headless renders).
    pub fn is_interactive(&self) -> bool {
        self.cameras.is_interactive()
    }

    /// The next 3-D view over `rect`, framed by `framing`; the user may orbit and zoom it.
    pub fn view(&mut self, ui: &mut egui::Ui, id: egui::Id, rect: egui::Rect, framing: Framing) -> View {
        self.cameras.view(ui, id, rect, framing, true, &self.theme)
    }

    /// [`Self::view`], whose drags are the scene's own while `held` (a handle is held, an
    /// object is being turned): the user still zooms it, but dragging does not orbit.
    pub fn view_held(
        &mut self,
        ui: &mut egui::Ui,
        id: egui::Id,
        rect: egui::Rect,
        framing: Framing,
        held: bool,
    ) -> View {
        self.cameras.view(ui, id, rect, framing, !held, &self.theme)
    }

    /// The camera the next view with `framing` will look through (for a hit test before it).
    pub fn next_camera(&self, framing: Framing) -> Camera {
        self.cameras.next_camera(framing)
    }
}

/// Static description of a scene.
pub struct SceneInfo {
    /// URL name (`scene=` value in `spec/rotations.md`).
    pub name: &'static str,
    pub title: &'static str,
    /// A short title for the top bar's tabs.
    pub tab: &'static str,
    /// The lecture slides it serves.
    pub slides: &'static str,
    /// One short paragraph shown under the view.
    pub caption: &'static str,
    /// The URL keys it reads besides the common ones: `state::names_of::<Self>`, the names in
    /// its key table ([`Lesson::keys`]), so they are declared once.
    pub keys: fn() -> Vec<&'static str>,
    /// Its stop on the route ("Start here"): a paragraph and a task per step.
    pub route: route::Stop,
    /// The states the label tests render (`tests/render/labels.rs`), as keys after
    /// `scene=NAME&` (`""`: the defaults): one for each preset or step that changes what is
    /// labelled, so a new scene is checked with its own.
    pub label_states: &'static [&'static str],
}

/// A scene's lesson as URL state: its description, its key table (each key declared once), the
/// state the keys are read over, and what follows from them once read. [`SceneState`] — how
/// every scene reads and writes its keys — comes from it, so that protocol is written once.
pub trait Lesson: Default + 'static {
    /// The scene's static description (a `const`, so that [`entry`] builds its registry line).
    const INFO: &'static SceneInfo;

    /// Its URL keys.
    fn keys() -> &'static [state::Key<Self>];

    /// The state before the keys are read: the defaults.
    fn fresh() -> Self {
        Self::default()
    }

    /// After the keys are read: what follows from them (the text fields that show the values
    /// read, a simulation run to the step asked for); anything it cannot do goes in `notes`.
    fn after_read(&mut self, _notes: &mut Vec<String>) {}
}

/// A scene's URL state, as the app sees it through `dyn Scene`; every [`Lesson`] has it.
pub trait SceneState {
    fn info(&self) -> &'static SceneInfo;

    /// Resets to defaults and applies `state`'s keys; each bad value is reported in `notes`
    /// (shown to the user) and its key keeps the default.
    fn read_state(&mut self, state: &HashState, notes: &mut Vec<String>);

    /// Writes this scene's keys (not `scene`, `cam`, `embed`).
    fn write_state(&self, state: &mut HashState);
}

impl<T: Lesson> SceneState for T {
    fn info(&self) -> &'static SceneInfo {
        T::INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = T::fresh();
        state::read(T::keys(), self, hash, notes);
        self.after_read(notes);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(T::keys(), self, hash);
    }
}

pub trait Scene: SceneState {
    /// The paragraph under the view: at a step, what that step shows ([`Scene::step_caption`]),
    /// else the scene's caption (a scene whose parts have their own may override this).
    fn caption(&self) -> &'static str {
        self.current_step().and_then(|i| self.step_caption(i)).unwrap_or(self.info().caption)
    }

    /// What step `i` of [`Scene::steps`] shows, in one short paragraph: the caption while the
    /// scene is at that step. `None`: the scene's caption.
    fn step_caption(&self, _i: usize) -> Option<&'static str> {
        None
    }

    /// The title an embed shows over the view: the scene's, or one that says what this state
    /// shows where that differs from the scene's usual view (a long-way slerp says so).
    fn title(&self) -> String {
        self.info().title.to_owned()
    }

    /// The side panel's controls.
    fn panel(&mut self, ui: &mut egui::Ui, theme: &Theme);

    /// The few controls and readouts that carry the lesson, for embeds (`controls=min`, the
    /// embed default): drawn in a strip under the view. Scenes without any leave the default.
    fn essentials(&mut self, _ui: &mut egui::Ui, _theme: &Theme) {}

    /// Whether [`Scene::essentials`] draws anything (no strip otherwise).
    fn has_essentials(&self) -> bool {
        false
    }

    /// The 3-D view(s) inside `rect`.
    fn view(&mut self, ui: &mut egui::Ui, rect: egui::Rect, cx: &mut SceneCx<'_>);

    /// True while an animation plays (the app then asks for repaints; otherwise it idles).
    fn is_animating(&self) -> bool {
        false
    }

    /// The scene's steps in lecture order, by title: the presenter walks every step of every
    /// scene with PageDown / PageUp (the app's one step model, [`crate::app`]). Empty: no steps.
    fn steps(&self) -> &'static [&'static str] {
        &[]
    }

    /// The step (index into [`Scene::steps`]) the scene's state is at, if it is at one.
    fn current_step(&self) -> Option<usize> {
        None
    }

    /// Shows step `i` of [`Scene::steps`] (out of range: ignored). Afterwards
    /// [`Scene::current_step`] is `Some(i)` (a test holds every scene to it).
    fn show_step(&mut self, _i: usize) {}

    /// While a question about this scene is open (a predict or compute exercise, before it is
    /// answered or shown), the scene leaves out of its view what would give the answer away:
    /// readouts, plots, paths, the object already turned. The app holds back the rest itself:
    /// the side panel, the caption, the description for screen readers, and in the state the
    /// keys the exercise's reveal sets (`exercise::Problem::mask_answer`).
    fn hide_answers(&mut self, _hidden: bool) {}

    /// The key values in words and numbers, for screen readers (mirrored into a DOM live region
    /// on the web, where the canvas alone is invisible to them). One or two short sentences.
    fn describe(&self) -> String {
        String::new()
    }
}

/// A rotation in words: "49.2° about (0.169, 0.713, 0.680); quaternion w x y z = (…)".
pub fn describe_rotation(q: glam::DQuat) -> String {
    use crate::ui::widgets::fmt_num;
    let aa = crate::math::axis_angle_from_quat(q);
    let w = crate::math::to_wxyz(q);
    format!(
        "{} degrees about ({}, {}, {}); quaternion w, x, y, z = ({}, {}, {}, {})",
        fmt_num(aa.angle.to_degrees(), 1),
        fmt_num(aa.axis.x, 3),
        fmt_num(aa.axis.y, 3),
        fmt_num(aa.axis.z, 3),
        fmt_num(w[0], 4),
        fmt_num(w[1], 4),
        fmt_num(w[2], 4),
        fmt_num(w[3], 4)
    )
}

/// One registry line: a scene's description and how to build it. The app builds a scene only
/// when it is first shown, so start-up (and the first frame) pays for one scene, not ten.
pub struct Entry {
    pub info: &'static SceneInfo,
    pub make: fn() -> Box<dyn Scene>,
}

/// The registry line of scene `S`: its description from its [`Lesson`], so it is said once.
pub const fn entry<S: Scene + Lesson>() -> Entry {
    Entry { info: S::INFO, make: make::<S> }
}

fn make<S: Scene + Default + 'static>() -> Box<dyn Scene> {
    Box::new(S::default())
}

/// Every scene, in lecture order.
pub static REGISTRY: &[Entry] = &[
    entry::<representations::Representations>(),
    entry::<matrix_drift::MatrixDrift>(),
    entry::<euler::Euler>(),
    entry::<gimbal::Gimbal>(),
    entry::<axis_angle::AxisAngle>(),
    entry::<quaternion::Quaternion>(),
    entry::<hypersphere::Hypersphere>(),
    entry::<slerp::Slerp>(),
    entry::<squad::Squad>(),
    entry::<paths::Paths>(),
    entry::<arcball::Arcball>(),
];

/// The scenes' URL names, in lecture order.
pub fn names() -> impl Iterator<Item = &'static str> {
    REGISTRY.iter().map(|e| e.info.name)
}

/// The registry index of the scene `state` names (`scene=`): the spec's default
/// ([`DEFAULT_SCENE`]) when `scene` is missing (no error) or names no scene in the registry
/// (with an error that lists them).
pub fn from_state(state: &HashState) -> (usize, Option<HashValueError>) {
    let default = names().position(|n| n == DEFAULT_SCENE).unwrap_or(0);
    let Some(v) = state.get("scene") else { return (default, None) };
    let found = match state.scene_name() {
        Some(Ok(name)) => names().position(|n| n == name),
        _ => None,
    };
    match found {
        Some(i) => (i, None),
        None => {
            let expected = names().collect::<Vec<_>>().join(", ");
            let message = format!("unknown scene (expected one of {expected})");
            (default, Some(HashValueError { key: "scene".to_owned(), value: v.to_owned(), message }))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The exercises (listed in `exercise`, the layer below) follow the registry: every scene
    /// has some, each names a scene of the registry, and they come in its order.
    #[test]
    fn the_exercises_follow_the_registry() {
        let mut scenes: Vec<&str> = crate::exercise::all().iter().map(|e| e.scene).collect();
        scenes.dedup();
        assert_eq!(scenes, names().collect::<Vec<_>>(), "the exercises' scenes and the registry disagree");
    }

    /// Every step of every scene has a caption of its own: walking the steps, the text under the
    /// views changes with each, and none is empty (a step's title alone is not enough).
    #[test]
    fn each_step_has_its_own_caption() {
        for e in REGISTRY {
            let mut s = (e.make)();
            let n = s.steps().len();
            let mut seen: Vec<&'static str> = Vec::new();
            for i in 0..n {
                s.show_step(i);
                let c = s.caption();
                assert!(c.len() > 60, "{} step {}: caption {c:?}", e.info.name, i + 1);
                // The glossary's "Terms" row under it still has something to offer.
                assert!(!glossary::terms_in(c).is_empty(), "{} step {}: no glossary term in {c:?}", e.info.name, i + 1);
                assert!(
                    !seen.contains(&c),
                    "{} step {} ({}): the same caption as an earlier step",
                    e.info.name,
                    i + 1,
                    s.steps()[i]
                );
                seen.push(c);
            }
        }
    }
}
