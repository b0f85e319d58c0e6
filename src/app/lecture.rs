//! The lecture: the scenes in lecture order, each built when first shown and kept with its own
//! cameras for the session, and the walk through every step of every scene (PageDown, the
//! step bar, the route).

use egui::{Align2, Ui};

use super::steps;
use crate::scenes::{self, Scene, SceneCx, SceneInfo};
use crate::spec::hash::HashState;
use crate::ui::Theme;
use crate::ui::viewport::{KeyZoom, Orbit, ViewCameras};

pub(super) struct Lecture {
    /// One slot per registry entry, built when first shown and kept for the session, so leaving
    /// a scene and coming back finds it as it was.
    scenes: Vec<Option<Box<dyn Scene>>>,
    /// Each scene's own orbit and per-view zoom, kept like the scene.
    cameras: Vec<ViewCameras>,
    /// The step the walk last showed in each scene (where it goes on from when the scene's
    /// state has since left its steps).
    walked: Vec<Option<usize>>,
    /// The scene shown (registry index).
    current: usize,
    /// Frames still to draw after a scene switch, so the view pool frees the old scene's
    /// targets now rather than at the next input (see `viewport::KEEP_FRAMES`).
    settle_frames: u64,
    /// The scene changed since the last painted frame (its first frame frees the old scene's
    /// targets).
    pub new_scene: bool,
}

/// Where one step of the walk went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Walked {
    /// To another step (in this scene, or into another one: `left` the scene that was shown).
    Moved { left: bool },
    /// Past the last step of the last scene: nothing moved.
    End,
    /// Before the first step of the first scene: nothing moved.
    Start,
}

impl Lecture {
    pub(super) fn new() -> Self {
        let n = scenes::REGISTRY.len();
        Self {
            scenes: (0..n).map(|_| None).collect(),
            cameras: vec![ViewCameras::default(); n],
            walked: vec![None; n],
            current: 0,
            settle_frames: 0,
            new_scene: false,
        }
    }

    /// The scene shown (registry index).
    pub(super) fn current(&self) -> usize {
        self.current
    }

    /// The current scene's description.
    pub(super) fn info(&self) -> &'static SceneInfo {
        scenes::REGISTRY[self.current].info
    }

    /// The current scene, built on first use.
    pub(super) fn scene(&mut self) -> &mut dyn Scene {
        let make = scenes::REGISTRY[self.current].make;
        self.scenes[self.current].get_or_insert_with(make).as_mut()
    }

    /// The current scene where it was built (writing an unbuilt one's state would write defaults).
    pub(super) fn built(&self) -> Option<&dyn Scene> {
        self.scenes[self.current].as_deref()
    }

    /// The current scene's cameras.
    pub(super) fn cameras(&self) -> &ViewCameras {
        &self.cameras[self.current]
    }

    /// Shows scene `scene` with `cameras` and `state`'s keys (a URL state applied); returns
    /// whether the scene changed.
    pub(super) fn open(
        &mut self,
        scene: usize,
        cameras: ViewCameras,
        state: &HashState,
        notes: &mut Vec<String>,
    ) -> bool {
        let changed = scene != self.current;
        if changed {
            self.left_scene();
        }
        self.current = scene;
        self.cameras[scene] = cameras;
        self.scene().read_state(state, notes);
        changed
    }

    /// Shows scene `target` as the user left it (or fresh, the first time), with its own
    /// camera; returns whether it changed.
    pub(super) fn switch(&mut self, target: usize) -> bool {
        if target == self.current || target >= self.scenes.len() {
            return false;
        }
        self.current = target;
        if self.scenes[target].is_none() {
            self.scene().read_state(&HashState::new(), &mut Vec::new());
        }
        self.left_scene();
        true
    }

    /// Scene `target` at its step `step` (where it has one; the route's and the deck's jumps).
    pub(super) fn show_step(&mut self, target: usize, step: usize) -> bool {
        let changed = self.switch(target);
        if step < self.scene().steps().len() {
            self.scene().show_step(step);
            self.walked[self.current] = Some(step);
        }
        changed
    }

    /// The view pool's side of a scene change: the next frame frees the old scene's targets
    /// (`new_scene`), and a few more frames come so that nothing it kept lingers.
    fn left_scene(&mut self) {
        self.settle_frames = crate::ui::viewport::KEEP_FRAMES + 1;
        self.new_scene = true;
    }

    /// Whether a frame must follow this one: the scene animates, or a switch is settling.
    pub(super) fn needs_repaint(&mut self) -> bool {
        let settling = self.settle_frames > 0;
        self.settle_frames = self.settle_frames.saturating_sub(1);
        self.scene().is_animating() || settling
    }

    /// One step of the lecture forward (`delta` > 0) or back. A scene entered forward starts at
    /// its first step, backward at its last; the ends of the lecture say so instead of wrapping.
    /// `moving`: on the way to the step walked last (it goes on from there).
    pub(super) fn walk(&mut self, delta: i32, moving: bool) -> Walked {
        let walked = self.walked[self.current];
        let at = if moving { walked } else { self.scene().current_step().or(walked) };
        // Only the scene walked into is built (it is shown next anyway).
        let current = self.current;
        let mut count = |i: usize| self.step_count(i);
        match walk(&mut count, scenes::REGISTRY.len(), current, at, delta) {
            Walk::To { scene, step } => {
                let left = self.switch(scene);
                if let Some(i) = step {
                    self.scene().show_step(i);
                }
                self.walked[scene] = step;
                Walked::Moved { left }
            }
            Walk::End => Walked::End,
            Walk::Start => Walked::Start,
        }
    }

    /// The caption under the views: the scene's; while the walk `moving` to a step, that
    /// step's (the views between two steps are at neither).
    pub(super) fn caption(&mut self, moving: bool) -> &'static str {
        let walked = self.walked[self.current].filter(|_| moving);
        let scene = self.scene();
        walked.and_then(|i| scene.step_caption(i)).unwrap_or_else(|| scene.caption())
    }

    /// The step bar for the current scene: its words, and which buttons lead anywhere.
    /// `within`: only through this scene's own steps (an embed is one scene; it gets no bar
    /// where the scene has no steps). `moving`: the walk is on its way to a step, which the
    /// bar names already.
    pub(super) fn step_bar(&mut self, within: bool, moving: bool) -> Option<steps::StepBar> {
        let current = self.current;
        let walked = self.walked[current];
        let scene = self.scene();
        let list = scene.steps();
        let at = if moving { walked } else { scene.current_step() };
        let n = list.len();
        if within && n == 0 {
            return None;
        }
        // Whether a step leads anywhere does not depend on the other scenes' steps: a count
        // of 1 for them builds none.
        let mut count = |i: usize| if i == current { n } else { 1 };
        let goes = |w: Walk| match w {
            Walk::To { scene, .. } => !within || scene == current,
            Walk::End | Walk::Start => false,
        };
        let from = at.or(walked);
        let back = goes(walk(&mut count, scenes::REGISTRY.len(), current, from, -1));
        let next = goes(walk(&mut count, scenes::REGISTRY.len(), current, from, 1));
        let title = at.and_then(|i| list.get(i)).copied().unwrap_or_default();
        let next_scene = scenes::REGISTRY.get(current + 1).map(|e| e.info.title);
        let label = steps::label(n, at, title, from.map_or(0, |i| i + 1), next_scene);
        Some(steps::StepBar { label, back, next })
    }

    /// How many steps scene `i` has (building it if it was never shown).
    fn step_count(&mut self, i: usize) -> usize {
        let make = scenes::REGISTRY[i].make;
        self.scenes[i].get_or_insert_with(make).steps().len()
    }

    /// The scene's views over `rect` (through its cameras), or a line saying why there are
    /// none (`gpu`: a 3-D view can be drawn).
    pub(super) fn views(&mut self, ui: &mut Ui, rect: egui::Rect, cx: ViewsCx) {
        if !cx.gpu {
            ui.painter().text(
                rect.center(),
                Align2::CENTER_CENTER,
                "No GPU renderer is available, so the 3-D view cannot be shown.",
                egui::FontId::proportional(16.0),
                cx.theme.text(),
            );
            return;
        }
        let cameras = &mut self.cameras[self.current];
        cameras.begin_frame(cx.orbit, KeyZoom::pressed(ui, rect, cx.typing));
        let mut scene_cx = SceneCx { theme: cx.theme, cameras, time: cx.time };
        let scene = self.scenes[self.current].get_or_insert_with(scenes::REGISTRY[self.current].make);
        scene.view(ui, rect, &mut scene_cx);
    }
}

/// What [`Lecture::views`] draws with.
pub(super) struct ViewsCx {
    pub theme: Theme,
    pub time: f64,
    pub orbit: Orbit,
    /// A field has the keys (`+`/`−` are its own).
    pub typing: bool,
    pub gpu: bool,
}

/// Where one step of the walk goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Walk {
    /// Scene `scene`, at step `step` (`None`: a scene without steps, as it was left).
    To { scene: usize, step: Option<usize> },
    /// Past the last step of the last scene.
    End,
    /// Before the first step of the first scene.
    Start,
}

/// One step (`delta` > 0 forward) from scene `scene` at step `at` (`None`: at none of its
/// steps), of `scenes` scenes where scene `i` has `count(i)` steps: on through the scene's
/// steps, then into the next scene at its first step (backward: the previous scene at its last).
fn walk(count: &mut dyn FnMut(usize) -> usize, scenes: usize, scene: usize, at: Option<usize>, delta: i32) -> Walk {
    let n = count(scene);
    if delta > 0 {
        let next = at.map_or(0, |i| i + 1);
        if next < n {
            Walk::To { scene, step: Some(next) }
        } else if scene + 1 < scenes {
            Walk::To { scene: scene + 1, step: (count(scene + 1) > 0).then_some(0) }
        } else {
            Walk::End
        }
    } else {
        match at {
            Some(i) if i > 0 && i <= n => Walk::To { scene, step: Some(i - 1) },
            _ if scene > 0 => Walk::To { scene: scene - 1, step: count(scene - 1).checked_sub(1) },
            _ => Walk::Start,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_walk_goes_through_every_step_in_order_and_stops_at_the_ends() {
        // Three scenes: two steps, none, three.
        let counts = [2, 0, 3];
        let mut at = (0, Some(0));
        let mut seen = vec![at];
        loop {
            match walk(&mut |i| counts[i], counts.len(), at.0, at.1, 1) {
                Walk::To { scene, step } => at = (scene, step),
                Walk::End => break,
                Walk::Start => panic!("forward reached the start"),
            }
            seen.push(at);
        }
        assert_eq!(seen, [(0, Some(0)), (0, Some(1)), (1, None), (2, Some(0)), (2, Some(1)), (2, Some(2))]);
        // And back the same way, entering each scene at its last step.
        let mut back = vec![at];
        loop {
            match walk(&mut |i| counts[i], counts.len(), at.0, at.1, -1) {
                Walk::To { scene, step } => at = (scene, step),
                Walk::Start => break,
                Walk::End => panic!("backward reached the end"),
            }
            back.push(at);
        }
        back.reverse();
        assert_eq!(back, seen);
        // A scene whose state left its steps (and was never walked) starts at its first step.
        assert_eq!(walk(&mut |i| counts[i], counts.len(), 2, None, 1), Walk::To { scene: 2, step: Some(0) });
    }

    #[test]
    fn every_scene_shows_each_of_its_steps() {
        for e in scenes::REGISTRY {
            let mut s = (e.make)();
            let n = s.steps().len();
            for i in (0..n).chain((0..n).rev()) {
                s.show_step(i);
                assert_eq!(s.current_step(), Some(i), "{}: step {i} ({})", e.info.name, s.steps()[i]);
            }
            // The loop ends at step 0; a step past the end leaves it there.
            s.show_step(n);
            assert!(n == 0 || s.current_step() == Some(0), "{}: a step past the end changed it", e.info.name);
        }
    }
}
