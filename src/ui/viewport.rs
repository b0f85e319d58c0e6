//! The 3-D viewport inside egui: GPU resources live in egui-wgpu's `CallbackResources`
//! ([`GpuViews`], built once); each frame a [`View`] collects draw data and labels and adds a
//! paint callback that carries only that frame's values.

use crate::render::{Blitter, Camera, Color, DrawData, Renderer, ViewTarget};
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_number, format_quat_spec};
use eframe::egui_wgpu;
use egui::{Align2, FontId, Id, Pos2, Rect, Response, Sense, Vec2};
use glam::{DQuat, DVec2, DVec3};
use std::collections::HashMap;

/// Frames a view target may go undrawn before it is freed: a scene switch, a resize or a
/// view that goes away leaves its 4×MSAA colour + depth + resolve textures behind, and
/// without a lifetime they would pile up for every view id ever drawn.
pub const KEEP_FRAMES: u64 = 2;

/// One view's GPU target and the bind group that shows it, stamped with the pool frame that
/// last drew it.
struct PooledView {
    target: ViewTarget,
    bind: wgpu::BindGroup,
    last_used: u64,
}

/// Everything on the GPU that the 3-D views need, stored once in `CallbackResources`.
///
/// View targets live in a pool (as re_renderer's resource pools do): each is stamped with the
/// frame that last drew it and freed once unused for more than [`KEEP_FRAMES`] frames; a view
/// drawn for the first time takes over a same-size target nobody drew this frame, so switching
/// between scenes of the same layout allocates nothing.
pub struct GpuViews {
    renderer: Renderer,
    blitter: Blitter,
    views: HashMap<Id, PooledView>,
    /// Frames this pool has drawn (a frame is the `prepare` calls between two `finish_prepare`s).
    frame: u64,
    /// Inside a frame: between its first `prepare` and its `finish_prepare`.
    in_frame: bool,
    /// This frame is the first of a new scene: what no view has drawn yet is the old scene's.
    switching: bool,
}

impl GpuViews {
    /// For egui passes that draw into `target_format` (egui-wgpu's one-sample pass).
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        Self {
            renderer: Renderer::new(device),
            blitter: Blitter::new(device, target_format),
            views: HashMap::new(),
            frame: 0,
            in_frame: false,
            switching: false,
        }
    }

    /// Stores the resources in an egui-wgpu renderer so paint callbacks can reach them.
    pub fn install(device: &wgpu::Device, renderer: &mut egui_wgpu::Renderer, target_format: wgpu::TextureFormat) {
        renderer.callback_resources.insert(Self::new(device, target_format));
    }

    /// View targets alive now (each is an MSAA colour, a depth and a resolved texture).
    pub fn live_targets(&self) -> usize {
        self.views.len()
    }

    /// Bytes of texture memory the live view targets hold (4 bytes a sample: colour, depth
    /// and the one-sample resolve).
    pub fn target_bytes(&self) -> u64 {
        let per_pixel = 4 * u64::from(crate::render::gpu::SAMPLES) * 2 + 4;
        self.views.values().map(|v| v.target.size().iter().map(|&s| u64::from(s)).product::<u64>() * per_pixel).sum()
    }

    /// Frees every view target (they are made again on the next frame that draws them).
    pub fn free_targets(&mut self) {
        self.views.clear();
    }

    fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &ViewFrame,
    ) {
        self.begin_frame();
        let now = self.frame;
        if !self.views.contains_key(&frame.id) {
            // A same-size target that no view has drawn this frame (the scene before this one).
            let spare = self
                .views
                .iter()
                .find(|(_, v)| v.last_used != now && v.target.size() == frame.size_px)
                .map(|(id, _)| *id);
            if let Some(v) = spare.and_then(|id| self.views.remove(&id)) {
                self.views.insert(frame.id, v);
            }
        }
        if self.switching && !self.views.contains_key(&frame.id) {
            // The old scene's targets go before the new one's are made, not KEEP_FRAMES later:
            // the two scenes' targets are never alive together. (WebGPU implementations pool
            // the memory they sub-allocate small textures from, so a peak stays with the page.)
            self.views.retain(|_, v| v.last_used == now);
        }
        let view = match self.views.entry(frame.id) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(e) => {
                let target = ViewTarget::new(device, &self.renderer, frame.size_px);
                let bind = self.blitter.bind(device, &target);
                e.insert(PooledView { target, bind, last_used: now })
            }
        };
        if view.target.size() != frame.size_px {
            view.target = ViewTarget::new(device, &self.renderer, frame.size_px);
            view.bind = self.blitter.bind(device, &view.target);
        }
        view.last_used = now;
        self.renderer.render(device, queue, encoder, &mut view.target, &frame.draw, frame.pixels_per_point);
    }

    /// At the first `prepare` of a frame: the pool's clock moves on.
    fn begin_frame(&mut self) {
        if !self.in_frame {
            self.in_frame = true;
            self.frame += 1;
        }
    }

    /// After the last `prepare` of a frame: frees the targets that have gone unused too long.
    fn end_frame(&mut self) {
        self.switching = false;
        if std::mem::take(&mut self.in_frame) {
            let now = self.frame;
            self.views.retain(|_, v| now - v.last_used <= KEEP_FRAMES);
        }
    }
}

/// Ages the view pool: call once a frame (the app does), so the targets of views that went
/// away are freed even in frames that draw no view at all (a scene whose views do not fit).
/// `new_scene`: this is a new scene's first frame, so targets its views cannot take over are
/// freed before its own are made.
pub fn mark_frame(ui: &egui::Ui, new_scene: bool) {
    let painter = ui.ctx().layer_painter(egui::LayerId::background());
    // An empty viewport: egui-wgpu runs `prepare`/`finish_prepare` for it but never paints it.
    let rect = Rect::from_min_size(painter.clip_rect().min, Vec2::ZERO);
    painter.add(egui_wgpu::Callback::new_paint_callback(rect, FrameClock { new_scene }));
}

/// The paint callback behind [`mark_frame`].
struct FrameClock {
    new_scene: bool,
}

impl egui_wgpu::CallbackTrait for FrameClock {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(views) = resources.get_mut::<GpuViews>() {
            views.begin_frame();
            views.switching |= self.new_scene;
        }
        Vec::new()
    }

    fn finish_prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(views) = resources.get_mut::<GpuViews>() {
            views.end_frame();
        }
        Vec::new()
    }

    fn paint(&self, _: egui::PaintCallbackInfo, _: &mut wgpu::RenderPass<'static>, _: &egui_wgpu::CallbackResources) {}
}

/// One view's values for one frame.
struct ViewFrame {
    id: Id,
    size_px: [u32; 2],
    pixels_per_point: f32,
    draw: DrawData,
}

impl egui_wgpu::CallbackTrait for ViewFrame {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(views) = resources.get_mut::<GpuViews>() {
            views.prepare(device, queue, encoder, self);
        }
        Vec::new()
    }

    fn finish_prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(views) = resources.get_mut::<GpuViews>() {
            views.end_frame();
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(views) = resources.get::<GpuViews>()
            && let Some(view) = views.views.get(&self.id)
        {
            views.blitter.draw(pass, &view.bind);
        }
    }
}

/// A text label anchored to a 3-D point.
struct Label {
    at: DVec3,
    text: String,
    color: egui::Color32,
    /// Offset from the projected point, in points.
    offset: Vec2,
    align: Align2,
    priority: Priority,
}

/// Which labels the placer seats first: reference labels (shells, axis names, hints) give way
/// to the scene's own, so where room is short they are the ones left out.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Priority {
    /// The scene's points, keys and readouts.
    #[default]
    Primary,
    /// Reference marks of the picture (drawn in the faint shade).
    Reference,
}

/// A label a drawing routine hands back for its view to place ([`View::place`]): where, what,
/// its role colour and whether it gives way.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewLabel {
    pub at: DVec3,
    pub text: String,
    pub color: Color,
    pub priority: Priority,
}

impl ViewLabel {
    /// One of the scene's own labels.
    pub fn new(at: DVec3, text: impl Into<String>, color: Color) -> Self {
        Self { at, text: text.into(), color, priority: Priority::Primary }
    }

    /// A reference label (gives way, see [`Priority::Reference`]).
    pub fn reference(at: DVec3, text: impl Into<String>, color: Color) -> Self {
        Self { priority: Priority::Reference, ..Self::new(at, text, color) }
    }
}

/// One 3-D view being built this frame: fill `draw`, add labels, then [`View::finish`].
pub struct View {
    pub id: Id,
    pub rect: Rect,
    pub draw: DrawData,
    pub response: Response,
    labels: Vec<Label>,
    /// Screen areas (points) no label may cover: the object a view is about ([`View::keep_labels_off`]).
    keep_off: Vec<Rect>,
    label_size: f32,
    halo: egui::Color32,
    /// For label text shades.
    theme: super::Theme,
}

/// How the pointer may move the camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orbit {
    /// Drag orbits (arcball), wheel/pinch/`+`/`−` zoom, double-click resets.
    Interactive,
    /// Fixed camera (headless renders, small multiples).
    Fixed,
}

/// The zoom factors a view accepts (`zoom` in the URL): 1 is the scene's framing.
pub const ZOOM_RANGE: std::ops::RangeInclusive<f64> = 0.25..=8.0;

/// Zoom factor of one wheel notch (in; out is its inverse): a few notches frame a detail
/// without overshooting it.
pub const WHEEL_NOTCH_ZOOM: f64 = 1.12;

/// What one notch of a wheel sends, per unit: browsers send 100 CSS pixels (Chrome, Edge;
/// 120 on some systems, 200 on high-resolution wheels), 3 lines (Firefox) or 1 line (native
/// windows); trackpads send many small pixel deltas.
const POINTS_PER_NOTCH: f32 = 50.0;

/// Wheel notches in `events` (positive: in, toward the content), whatever their unit: each event
/// counts at most one notch, so a notch is [`WHEEL_NOTCH_ZOOM`] however large the platform's
/// delta, while small trackpad deltas add up smoothly. Ctrl/Cmd+wheel is egui's zoom gesture
/// (`zoom_delta`, as a trackpad pinch), so it is left to that.
pub fn wheel_notches(events: &[egui::Event]) -> f64 {
    events
        .iter()
        .filter_map(|e| match e {
            egui::Event::MouseWheel { unit, delta, modifiers, .. } if !modifiers.command && !modifiers.ctrl => {
                // A horizontal wheel (or Shift+wheel, which some browsers turn sideways) zooms too.
                let d = if delta.y != 0.0 { delta.y } else { delta.x };
                let notches = match unit {
                    egui::MouseWheelUnit::Point => d / POINTS_PER_NOTCH,
                    egui::MouseWheelUnit::Line | egui::MouseWheelUnit::Page => d,
                };
                Some(f64::from(notches.clamp(-1.0, 1.0)))
            }
            _ => None,
        })
        .filter(|n| n.is_finite())
        .sum()
}

/// How a scene frames one view's content, before the user's zoom: the scene says what fits,
/// the view owns the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// Eye-to-target distance at zoom 1, world units (> 0).
    pub distance: f64,
    /// The point the view looks at and orbits, world units.
    pub target: DVec3,
    /// A flat diagram seen from one side keeps this `world_from_camera`; `None` follows the
    /// scene's shared orbit.
    pub orientation: Option<DQuat>,
}

impl Default for Framing {
    fn default() -> Self {
        Self::at(Camera::default().distance)
    }
}

impl Framing {
    /// Looking at the origin from `distance` (world units).
    pub const fn at(distance: f64) -> Self {
        Self { distance, target: DVec3::ZERO, orientation: None }
    }

    /// The same framing looking at `target` (world units).
    pub fn looking_at(self, target: DVec3) -> Self {
        Self { target, ..self }
    }

    /// The same framing from a fixed `world_from_camera` (the user zooms it but does not orbit it).
    pub fn oriented(self, world_from_camera: DQuat) -> Self {
        Self { orientation: Some(world_from_camera), ..self }
    }
}

/// The user's hold on one scene's views, kept per scene: one orbit shared by its views (`cam`
/// in the URL) and a zoom factor per view, in the order the scene begins them (`zoom`). Scenes
/// only give [`Framing`]s; only input (or a deep link) changes this.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewCameras {
    /// The shared orbit: `world_from_camera` of every view without a fixed orientation.
    pub orbit: DQuat,
    /// Whether the orbit was moved from the default (only then is `cam` written).
    pub orbit_moved: bool,
    /// Zoom factor per view (within [`ZOOM_RANGE`]); views past the end are at 1.
    pub zoom: Vec<f64>,
    /// This frame: views begun so far, what the pointer may do, and a `+`/`−` press.
    next: usize,
    input: Orbit,
    key_zoom: Option<KeyZoom>,
}

/// A `+`/`−` press this frame: the factor, and whether it goes to every view (the pointer is
/// over none) or only to the one under the pointer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyZoom {
    pub factor: f64,
    pub every_view: bool,
}

/// Zoom factor a `+` or `−` press gives.
const KEY_ZOOM_STEP: f64 = 1.25;

impl KeyZoom {
    /// A bare `+` (or `=`, its unshifted key) / `−` press this frame, while no widget has focus
    /// (`typing`: a text field takes the keys): for the view under the pointer, or every view
    /// when the pointer is not over the scene's `views` area.
    pub fn pressed(ui: &egui::Ui, views: Rect, typing: bool) -> Option<Self> {
        if typing {
            return None;
        }
        ui.input(|i| {
            if i.modifiers.ctrl || i.modifiers.command || i.modifiers.alt {
                return None; // Ctrl +/− is the page's (egui's) own zoom
            }
            let zoom_in = i.key_pressed(egui::Key::Plus) || i.key_pressed(egui::Key::Equals);
            let zoom_out = i.key_pressed(egui::Key::Minus);
            let factor = match (zoom_in, zoom_out) {
                (true, false) => KEY_ZOOM_STEP,
                (false, true) => 1.0 / KEY_ZOOM_STEP,
                _ => return None,
            };
            let every_view = !i.pointer.hover_pos().is_some_and(|p| views.contains(p));
            Some(Self { factor, every_view })
        })
    }
}

impl Default for ViewCameras {
    fn default() -> Self {
        Self {
            orbit: Camera::default_orientation(),
            orbit_moved: false,
            zoom: Vec::new(),
            next: 0,
            input: Orbit::Fixed,
            key_zoom: None,
        }
    }
}

impl ViewCameras {
    /// The cameras a URL state asks for: `cam=` (the orbit, a rotation spec) and `zoom=` (a
    /// factor per view, in view order, within [`ZOOM_RANGE`]). A bad value is said in `notes`
    /// and that key keeps its default.
    pub fn from_keys(state: &HashState, notes: &mut Vec<String>) -> Self {
        let mut cameras = Self::default();
        // A `cam` given counts as moved even when its value is bad: the link keeps saying `cam`.
        match state.get_rotation("cam") {
            None => {}
            Some(Ok(r)) => {
                notes.extend(r.warnings.iter().map(|w| format!("cam: {w}")));
                cameras.orbit = r.quat;
                cameras.orbit_moved = true;
            }
            Some(Err(e)) => {
                notes.push(format!("cam: {e} (using the default)"));
                cameras.orbit_moved = true;
            }
        }
        match state.get_f64_list_in("zoom", ZOOM_RANGE) {
            Some(Ok(zoom)) => zoom.iter().enumerate().for_each(|(i, &z)| cameras.set_zoom(i, z)),
            Some(Err(e)) => notes.push(format!("{e} (using the scene's framing)")),
            None => {}
        }
        cameras
    }

    /// Writes `cam=` (once the orbit was moved) and `zoom=` (three decimals are plenty for a
    /// view's scale; trailing 1s left out, the key too when all are 1).
    pub fn write_keys(&self, state: &mut HashState) {
        if self.orbit_moved {
            state.set("cam", &format_quat_spec(self.orbit));
        }
        let mut zoom: Vec<String> = self.zoom.iter().map(|&z| format_number((z * 1000.0).round() / 1000.0)).collect();
        while zoom.last().is_some_and(|z| z == "1") {
            zoom.pop();
        }
        if !zoom.is_empty() {
            state.set("zoom", &zoom.join(","));
        }
    }

    /// Starts a frame: views are counted from the first again; `input` says whether the
    /// pointer may orbit and zoom, `key_zoom` carries a `+`/`−` press.
    pub fn begin_frame(&mut self, input: Orbit, key_zoom: Option<KeyZoom>) {
        self.next = 0;
        self.input = input;
        self.key_zoom = key_zoom;
    }

    /// Whether pointer input may move the views (false in headless renders).
    pub fn is_interactive(&self) -> bool {
        self.input == Orbit::Interactive
    }

    /// View `index`'s zoom factor (1 where none was set).
    pub fn zoom_of(&self, index: usize) -> f64 {
        self.zoom.get(index).copied().unwrap_or(1.0)
    }

    /// Sets view `index`'s zoom, clamped into [`ZOOM_RANGE`] (a non-finite factor is ignored).
    pub fn set_zoom(&mut self, index: usize, zoom: f64) {
        if !zoom.is_finite() {
            return;
        }
        if self.zoom.len() <= index {
            self.zoom.resize(index + 1, 1.0);
        }
        self.zoom[index] = zoom.clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end());
        while self.zoom.last() == Some(&1.0) {
            self.zoom.pop();
        }
    }

    /// The camera view `index` looks through with `framing`.
    pub fn camera(&self, index: usize, framing: Framing) -> Camera {
        Camera {
            world_from_camera: framing.orientation.unwrap_or(self.orbit),
            distance: framing.distance / self.zoom_of(index),
            target: framing.target,
            ..Camera::default()
        }
    }

    /// The camera the next view begun with `framing` will look through (for hit tests that
    /// must run before the view decides whether to orbit).
    pub fn next_camera(&self, framing: Framing) -> Camera {
        self.camera(self.next, framing)
    }

    /// Starts the next 3-D view over `rect`: while interactive, dragging orbits the shared
    /// camera (unless `orbit` is false: a handle is held, or the drag is the scene's own),
    /// wheel, pinch and `+`/`−` zoom this view, double-click resets both.
    pub fn view(
        &mut self,
        ui: &mut egui::Ui,
        id: Id,
        rect: Rect,
        framing: Framing,
        orbit: bool,
        theme: &super::Theme,
    ) -> View {
        let index = self.next;
        self.next += 1;
        push_pass_rect(ui.ctx(), views_id(), rect);
        let response = ui.interact(rect, id, Sense::click_and_drag());
        if self.input == Orbit::Interactive {
            self.handle_input(ui, &response, rect, index, orbit && framing.orientation.is_none());
        }
        let camera = self.camera(index, framing);
        View::begin(id, rect, camera, response, theme)
    }

    /// Drag → arcball orbit, wheel/pinch/keys → this view's zoom, double-click → reset.
    fn handle_input(&mut self, ui: &egui::Ui, response: &Response, rect: Rect, index: usize, orbit: bool) {
        // Two fingers zoom; they do not orbit as well.
        let pinching = ui.input(|i| i.multi_touch().is_some());
        if orbit
            && !pinching
            && response.dragged_by(egui::PointerButton::Primary)
            && let Some(p1) = response.interact_pointer_pos()
        {
            let drag = view_drag_rotation(rect, p1 - response.drag_delta(), p1);
            if drag.is_finite() {
                // The drag turns the world in view space; the camera turns the other way.
                let turned = (self.orbit * drag.inverse()).normalize();
                if turned != self.orbit {
                    self.orbit = turned;
                    self.orbit_moved = true;
                }
            }
        }
        let mut factor = 1.0;
        if response.hovered() || response.dragged() {
            let (notches, zoom) = ui.input(|i| (wheel_notches(&i.events), i.zoom_delta()));
            factor *= WHEEL_NOTCH_ZOOM.powf(notches) * f64::from(zoom);
        }
        if let Some(k) = self.key_zoom
            && (k.every_view || response.hovered())
        {
            factor *= k.factor;
        }
        if factor.is_finite() && (factor - 1.0).abs() > 1e-9 {
            self.set_zoom(index, self.zoom_of(index) * factor);
        }
        if response.double_clicked() {
            if orbit {
                self.orbit = Camera::default_orientation();
                self.orbit_moved = false;
            }
            self.set_zoom(index, 1.0);
        }
    }
}

impl View {
    /// A view over `rect` through `camera`, its input already read (see [`ViewCameras::view`]).
    fn begin(id: Id, rect: Rect, camera: Camera, response: Response, theme: &super::Theme) -> Self {
        Self {
            id,
            rect,
            draw: DrawData::new(camera, theme.background()),
            response,
            labels: Vec::new(),
            keep_off: Vec::new(),
            label_size: 16.0,
            halo: theme.halo(),
            theme: *theme,
        }
    }

    /// Viewport size in points.
    pub fn size(&self) -> DVec2 {
        DVec2::new(f64::from(self.rect.width()), f64::from(self.rect.height()))
    }

    /// Where the world point `p` lands on screen (points), if in front of the camera.
    pub fn project(&self, p: DVec3) -> Option<Pos2> {
        let s = self.draw.camera.project(p, self.size())?;
        Some(self.rect.min + Vec2::new(s.x as f32, s.y as f32))
    }

    /// Keeps this view's labels off the ball of `radius` about `centre` (world units): the object
    /// the lesson is about, which a name laid over it would hide (in a small view a label's
    /// usual place next to its point often is on it). Labels move along a leader line, or are
    /// left out where there is no room.
    pub fn keep_labels_off(&mut self, centre: DVec3, radius: f64) {
        let Some(c) = self.project(centre) else { return };
        let right = self.draw.camera.world_from_camera * DVec3::X;
        let up = self.draw.camera.world_from_camera * DVec3::Y;
        let reach = [right, up].map(|d| self.project(centre + d * radius).map_or(0.0, |p| p.distance(c)));
        let r = reach[0].max(reach[1]);
        if r > 0.0 {
            self.keep_off.push(Rect::from_center_size(c, Vec2::splat(2.0 * r)));
        }
    }

    /// A label centred on the world point `at`.
    pub fn label(&mut self, at: DVec3, text: impl Into<String>, color: Color) {
        self.label_offset(at, text, color, Vec2::ZERO, Align2::CENTER_CENTER);
    }

    /// A label at `at` moved by `offset` points, anchored by `align`.
    pub fn label_offset(&mut self, at: DVec3, text: impl Into<String>, color: Color, offset: Vec2, align: Align2) {
        self.push_label(at, text.into(), color, offset, align, Priority::Primary);
    }

    /// A reference label centred on `at` (see [`Priority::Reference`]).
    pub fn reference_label(&mut self, at: DVec3, text: impl Into<String>, color: Color) {
        self.reference_label_offset(at, text, color, Vec2::ZERO, Align2::CENTER_CENTER);
    }

    /// A reference label at `at` moved by `offset` points, anchored by `align`.
    pub fn reference_label_offset(
        &mut self,
        at: DVec3,
        text: impl Into<String>,
        color: Color,
        offset: Vec2,
        align: Align2,
    ) {
        self.push_label(at, text.into(), color, offset, align, Priority::Reference);
    }

    /// The label a drawing routine handed back ([`ViewLabel`]), moved by `offset`, by `align`.
    pub fn place(&mut self, l: ViewLabel, offset: Vec2, align: Align2) {
        self.push_label(l.at, l.text, l.color, offset, align, l.priority);
    }

    fn push_label(&mut self, at: DVec3, text: String, color: Color, offset: Vec2, align: Align2, priority: Priority) {
        // Labels are text: the role's colour in its legible shade (see `Theme::ink`).
        self.labels.push(Label { at, text, color: self.theme.ink(color), offset, align, priority });
    }

    /// Adds the paint callback and then the labels over it.
    pub fn finish(self, ui: &mut egui::Ui) {
        let ppp = ui.ctx().pixels_per_point();
        // The same rounding egui-wgpu uses for the callback's viewport, so the blit is 1:1.
        let min = (self.rect.min.to_vec2() * ppp).round();
        let max = (self.rect.max.to_vec2() * ppp).round();
        let size = max - min;
        if size.x < 1.0 || size.y < 1.0 {
            return; // Minimised or collapsed: nothing to draw, and no zero-sized texture.
        }
        let painter = ui.painter_at(self.rect);
        // Where the lines run, so labels can keep off them (before the draw data goes to the GPU;
        // a view without labels needs no grid).
        let lines = (!self.labels.is_empty()).then(|| LineGrid::new(self.rect, &self.draw));
        let frame =
            ViewFrame { id: self.id, size_px: [size.x as u32, size.y as u32], pixels_per_point: ppp, draw: self.draw };
        let camera = frame.draw.camera;
        painter.add(egui_wgpu::Callback::new_paint_callback(self.rect, frame));
        let font = FontId::proportional(self.label_size);
        let view_size = DVec2::new(f64::from(self.rect.width()), f64::from(self.rect.height()));
        let inner = self.rect.shrink(3.0);
        // Reference labels (shells, axis names) give way to the others.
        // (Two levels: the primary ones first, each level in the order pushed.)
        let order = self.labels.iter().filter(|l| l.priority == Priority::Primary);
        let order: Vec<&Label> = order.chain(self.labels.iter().filter(|l| l.priority != Priority::Primary)).collect();
        // Text the scene or the app draws over the view (titles, captions) is no place for a label.
        let clear: Vec<Rect> = kept_clear(ui.ctx())
            .into_iter()
            .filter(|r| r.intersects(self.rect))
            .chain(self.keep_off.iter().copied())
            .collect();
        let mut placed: Vec<Rect> = clear.clone();
        let mut colors = Vec::with_capacity(order.len());
        let mut dropped = 0;
        let mut texts = Vec::with_capacity(order.len());
        for l in order {
            let Some(s) = camera.project(l.at, view_size) else { continue };
            let anchor = self.rect.min + Vec2::new(s.x as f32, s.y as f32);
            let galley = painter.layout_no_wrap(l.text.clone(), font.clone(), l.color);
            let crosses = |r: &Rect| lines.as_ref().is_some_and(|g| g.crosses(r, anchor));
            let spot = if l.priority == Priority::Reference {
                // A reference label gives way: off the lines where it can be, never over a marker
                // (a shell's angle over the point being taught hides what matters), else left out.
                let on_marker = |r: &Rect| lines.as_ref().is_some_and(|g| g.covers_marker(r, anchor));
                let clear = |r: &Rect| crosses(r) || on_marker(r);
                place_label_clear(anchor, l.offset, l.align, galley.size(), inner, &placed, &clear)
                    .or_else(|| place_label_clear(anchor, l.offset, l.align, galley.size(), inner, &placed, &on_marker))
            } else {
                place_label_off_lines(anchor, l.offset, l.align, galley.size(), inner, &placed, &crosses)
            };
            let Some(r) = spot else {
                dropped += 1;
                continue;
            };
            placed.push(r);
            colors.push(l.color);
            // Moved away from its point: a thin leader line says whose label it is.
            let wanted = l.align.anchor_size(anchor + l.offset, galley.size());
            if r.center().distance(wanted.center()) > galley.size().y * 1.5 {
                let end = r.expand(3.0).clamp(anchor);
                painter.line_segment([anchor, end], egui::Stroke::new(1.0, l.color.gamma_multiply(0.7)));
            }
            texts.push((r, galley, l.color));
        }
        // All leader lines first, then the labels: no leader runs over another label's text.
        for (r, galley, color) in texts {
            // 3 points round the text: the glyphs' edge sits on the solid halo, not its soft rim.
            painter.rect_filled(r.expand(3.0), 3.0, self.halo);
            painter.galley(r.min, galley, color);
        }
        let rects = placed.split_off(clear.len());
        let report = PlacedLabels { view: self.id, rect: self.rect, rects, colors, dropped, kept_clear: clear };
        let pass = ui.ctx().cumulative_pass_nr();
        ui.ctx().data_mut(|d| {
            let all: &mut LabelReport = d.get_temp_mut_or_default(label_report_id());
            if all.pass != pass {
                *all = LabelReport { pass, views: Vec::new() };
            }
            all.views.push(report);
        });
    }
}

/// The labels one view placed in a pass: their rectangles (points), text colours, and how many
/// found no room.
#[derive(Clone, Debug)]
pub struct PlacedLabels {
    pub view: Id,
    /// The view's own rectangle (points).
    pub rect: Rect,
    pub rects: Vec<Rect>,
    /// Each placed label's text colour, in the order of `rects`.
    pub colors: Vec<egui::Color32>,
    pub dropped: usize,
    /// The areas it kept its labels out of (see [`keep_clear`]).
    pub kept_clear: Vec<Rect>,
}

/// Rectangles gathered during one pass (areas kept clear, the views drawn): a new pass starts
/// an empty list, so nothing grows from frame to frame.
#[derive(Clone, Debug, Default)]
struct PassRects {
    pass: u64,
    rects: Vec<Rect>,
}

fn keep_clear_id() -> Id {
    Id::unique("rotlab keep clear")
}

fn views_id() -> Id {
    Id::unique("rotlab views drawn")
}

fn push_pass_rect(ctx: &egui::Context, id: Id, rect: Rect) {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|d| {
        let k: &mut PassRects = d.get_temp_mut_or_default(id);
        if k.pass != pass {
            *k = PassRects { pass, rects: Vec::new() };
        }
        k.rects.push(rect);
    });
}

fn pass_rects(ctx: &egui::Context, id: Id) -> Vec<Rect> {
    let pass = ctx.cumulative_pass_nr();
    ctx.data(|d| d.get_temp::<PassRects>(id).filter(|k| k.pass == pass).map(|k| k.rects)).unwrap_or_default()
}

/// Keeps the labels of views finished later in this pass out of `rect` (points): for text drawn
/// over a view after it, such as a view's title or an embed's title and link.
pub fn keep_clear(ctx: &egui::Context, rect: Rect) {
    push_pass_rect(ctx, keep_clear_id(), rect);
}

/// The areas kept clear so far in this pass (see [`keep_clear`]).
pub fn kept_clear(ctx: &egui::Context) -> Vec<Rect> {
    pass_rects(ctx, keep_clear_id())
}

/// The rectangles (points) of the 3-D views started so far in this pass, in view order: the
/// page's `data-rotlab-layout`, so tests and course pages need not guess where a view is.
pub fn views_drawn(ctx: &egui::Context) -> Vec<Rect> {
    pass_rects(ctx, views_id())
}

/// Text a scene puts over its views (a readout in a corner, a step's caption): placed before
/// the views are finished, so their labels keep out of it ([`keep_clear`]), and painted after
/// them, on its backplate, so nothing of the 3-D picture covers it.
pub struct Overlay {
    rect: Rect,
    galley: std::sync::Arc<egui::Galley>,
    halo: egui::Color32,
    color: egui::Color32,
}

impl Overlay {
    /// `text` in `corner` of `area`, 10 × 8 points in: shrunk to fit the width (down to 12
    /// points, then wrapped), and moved down (up, in a bottom corner) past anything already
    /// kept clear there, such as an embed's title and link.
    pub fn corner(ui: &egui::Ui, area: Rect, corner: Align2, text: &str, font: FontId, theme: &super::Theme) -> Self {
        let room = (area.width() - 20.0).max(40.0);
        let color = theme.text();
        let mut galley = ui.painter().layout_no_wrap(text.to_owned(), font.clone(), color);
        if galley.size().x > room {
            let size = (font.size * room / galley.size().x).max(12.0);
            galley = ui.painter().layout(text.to_owned(), FontId::new(size, font.family), color, room);
        }
        let inset = area.shrink2(Vec2::new(10.0, 8.0));
        let anchor = match corner.x() {
            egui::Align::Min => inset.left(),
            egui::Align::Center => inset.center().x,
            egui::Align::Max => inset.right(),
        };
        let top = corner.y() != egui::Align::Max;
        let y = if top { inset.top() } else { inset.bottom() };
        let mut rect = corner.anchor_size(Pos2::new(anchor, y), galley.size());
        // Past whatever is already there (a few hops: the title, then the link under it).
        for _ in 0..8 {
            let Some(blocker) = kept_clear(ui.ctx()).into_iter().find(|k| k.expand(3.0).intersects(rect.expand(3.0)))
            else {
                break;
            };
            let dy = if top { blocker.bottom() + 6.0 - rect.top() } else { blocker.top() - 6.0 - rect.bottom() };
            rect = rect.translate(Vec2::new(0.0, dy));
        }
        Self::at(ui, rect, galley, theme)
    }

    /// `galley` at `rect` (placed by the scene).
    pub fn at(ui: &egui::Ui, rect: Rect, galley: std::sync::Arc<egui::Galley>, theme: &super::Theme) -> Self {
        keep_clear(ui.ctx(), rect.expand(3.0));
        Self { rect, galley, halo: theme.halo(), color: theme.text() }
    }

    /// Where it sits (points).
    pub fn rect(&self) -> Rect {
        self.rect
    }

    /// Paints it: call after the views under it are finished.
    pub fn paint(self, ui: &egui::Ui) {
        ui.painter().rect_filled(self.rect.expand(3.0), 3.0, self.halo);
        ui.painter().galley(self.rect.min, self.galley, self.color);
    }
}

/// Every view's [`PlacedLabels`] of the latest pass (kept in the egui context's temp data).
#[derive(Clone, Debug, Default)]
pub struct LabelReport {
    pub pass: u64,
    pub views: Vec<PlacedLabels>,
}

fn label_report_id() -> Id {
    Id::unique("rotlab placed labels")
}

/// The labels placed in the latest pass of `ctx`, per view (for tests of label overlap).
pub fn placed_labels(ctx: &egui::Context) -> LabelReport {
    ctx.data(|d| d.get_temp::<LabelReport>(label_report_id())).unwrap_or_default()
}

/// The cells of a view that its drawn lines cross (a coarse occupancy grid, `CELL` points
/// square): cheap to ask whether a label's rectangle would sit on a line.
struct LineGrid {
    origin: Pos2,
    cols: usize,
    rows: usize,
    cells: Vec<bool>,
    /// The drawn markers (points), as wide as drawn: reference labels keep off them too.
    markers: Vec<(Pos2, f32)>,
}

impl LineGrid {
    const CELL: f32 = 6.0;

    fn new(rect: Rect, draw: &DrawData) -> Self {
        let cols = (rect.width() / Self::CELL).ceil().max(1.0) as usize;
        let rows = (rect.height() / Self::CELL).ceil().max(1.0) as usize;
        let mut grid = Self { origin: rect.min, cols, rows, cells: vec![false; cols * rows], markers: Vec::new() };
        let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        for s in &draw.segments {
            let (Some(a), Some(b)) = (draw.camera.project(s.a, size), draw.camera.project(s.b, size)) else { continue };
            if s.a == s.b {
                grid.markers.push((Pos2::new(a.x as f32, a.y as f32), s.width * 0.5));
            }
            // Half-cell steps along the segment mark every cell it passes.
            let steps = ((b - a).length() / f64::from(Self::CELL) * 2.0).ceil().clamp(1.0, 4096.0) as usize;
            for k in 0..=steps {
                let p = a.lerp(b, k as f64 / steps as f64);
                grid.mark(p.x as f32, p.y as f32);
            }
        }
        grid
    }

    fn mark(&mut self, x: f32, y: f32) {
        if x >= 0.0 && y >= 0.0 {
            let (c, r) = ((x / Self::CELL) as usize, (y / Self::CELL) as usize);
            if c < self.cols && r < self.rows {
                self.cells[r * self.cols + c] = true;
            }
        }
    }

    /// Whether `r` (screen points) covers part of a drawn marker other than the one at `anchor`.
    fn covers_marker(&self, r: &Rect, anchor: Pos2) -> bool {
        let local = anchor - self.origin.to_vec2();
        let r = r.translate(-self.origin.to_vec2());
        self.markers.iter().any(|&(p, radius)| p.distance(local) > radius + 1.0 && r.expand(radius).contains(p))
    }

    /// Whether a line runs under `r` (screen points), its edge cells given the benefit of the
    /// doubt. Lines within a cell or two of `anchor` do not count: the labelled point is often
    /// where lines end (an axis tip), and its label belongs right there.
    fn crosses(&self, r: &Rect, anchor: Pos2) -> bool {
        let near = 2.0 * Self::CELL;
        let local = anchor - self.origin.to_vec2();
        let r = r.translate(-self.origin.to_vec2()).shrink(1.0);
        let c0 = (r.left() / Self::CELL).floor().max(0.0) as usize;
        let r0 = (r.top() / Self::CELL).floor().max(0.0) as usize;
        let c1 = ((r.right() / Self::CELL).ceil().max(0.0) as usize).min(self.cols);
        let r1 = ((r.bottom() / Self::CELL).ceil().max(0.0) as usize).min(self.rows);
        (r0..r1).any(|row| {
            (c0..c1).any(|col| {
                let centre = egui::pos2((col as f32 + 0.5) * Self::CELL, (row as f32 + 0.5) * Self::CELL);
                self.cells[row * self.cols + col] && centre.distance(local) > near
            })
        })
    }
}

/// [`place_label`], but a spot near the anchor (up to two lines away) where no line runs under
/// the label (`crosses` says) is taken first; only when there is none does the label go where
/// [`place_label`] puts it, over the lines.
pub fn place_label_off_lines(
    anchor: Pos2,
    offset: Vec2,
    align: Align2,
    size: Vec2,
    inner: Rect,
    placed: &[Rect],
    crosses: &dyn Fn(&Rect) -> bool,
) -> Option<Rect> {
    place_label_clear(anchor, offset, align, size, inner, placed, crosses)
        .or_else(|| place_label(anchor, offset, align, size, inner, placed))
}

/// A spot near the anchor (up to two lines away) free of other labels where `blocked` says
/// nothing is under it, or `None`.
fn place_label_clear(
    anchor: Pos2,
    offset: Vec2,
    align: Align2,
    size: Vec2,
    inner: Rect,
    placed: &[Rect],
    blocked: &dyn Fn(&Rect) -> bool,
) -> Option<Rect> {
    candidates(anchor, offset, align, size, inner).take(10).find(|r| is_free(r, placed) && !blocked(r))
}

fn is_free(r: &Rect, placed: &[Rect]) -> bool {
    placed.iter().all(|p| !p.expand(2.0).intersects(r.expand(2.0)))
}

/// The spots [`place_label`] tries, in its order.
fn candidates(anchor: Pos2, offset: Vec2, align: Align2, size: Vec2, inner: Rect) -> impl Iterator<Item = Rect> {
    let keep_inside = move |r: Rect| {
        r.translate(egui::vec2(
            (inner.left() - r.left()).max(0.0) + (inner.right() - r.right()).min(0.0),
            (inner.top() - r.top()).max(0.0) + (inner.bottom() - r.bottom()).min(0.0),
        ))
    };
    let first = align.anchor_size(anchor + offset, size);
    // The mirror image through the anchor (a label right of its point goes left of it).
    let mirrored = Rect::from_center_size(anchor - (first.center() - anchor), size);
    let step = size.y + 4.0;
    [0.0f32, -1.0, 1.0, -2.0, 2.0, -3.0, 3.0, -4.0, 4.0]
        .into_iter()
        .flat_map(move |k| [first, mirrored].map(|base| keep_inside(base.translate(egui::vec2(0.0, k * step)))))
}

/// Where a label of `size` goes: at `anchor + offset` aligned by `align` if that is free, else
/// the first free spot among the same place mirrored to the other side of the anchor and each of
/// them moved up or down by whole line heights; `None` when all are taken (the label is left
/// out rather than drawn over another). Always kept whole inside `inner` (small iframes, points
/// near the edge).
pub fn place_label(
    anchor: Pos2,
    offset: Vec2,
    align: Align2,
    size: Vec2,
    inner: Rect,
    placed: &[Rect],
) -> Option<Rect> {
    candidates(anchor, offset, align, size, inner).find(|r| is_free(r, placed))
}

/// Shoemake's arcball rotation for a pointer move `p0 → p1` over `rect` (the ball fills the
/// shorter side), in the view frame (x right, y up, z towards the viewer).
pub fn view_drag_rotation(rect: Rect, p0: Pos2, p1: Pos2) -> DQuat {
    let radius = 0.5 * rect.width().min(rect.height()).max(1.0);
    let to_ball = |p: Pos2| {
        let d = (p - rect.center()) / radius;
        DVec2::new(f64::from(d.x), -f64::from(d.y))
    };
    crate::math::quat_from_arcball_drag(to_ball(p0), to_ball(p1))
}

/// The same drag as a world-frame rotation for an object seen through `camera`: apply it as
/// `q_new = drag * q` to turn the object the way the pointer moved.
pub fn world_drag_rotation(rect: Rect, camera: &Camera, p0: Pos2, p1: Pos2) -> DQuat {
    crate::math::quat_in_frame(camera.world_from_camera, view_drag_rotation(rect, p0, p1))
}

/// Splits `rect` into `n` equal views side by side, or stacked when `rect` is tall (phones),
/// with a 2-point gap.
pub fn split_rect(rect: Rect, n: usize) -> Vec<Rect> {
    let n = n.max(1);
    let stacked = rect.height() > rect.width() * 1.1;
    let gap = 2.0;
    (0..n)
        .map(|i| {
            let f0 = i as f32 / n as f32;
            let f1 = (i + 1) as f32 / n as f32;
            if stacked {
                let y0 = rect.top() + rect.height() * f0 + if i > 0 { gap / 2.0 } else { 0.0 };
                let y1 = rect.top() + rect.height() * f1 - if i + 1 < n { gap / 2.0 } else { 0.0 };
                Rect::from_x_y_ranges(rect.x_range(), y0..=y1)
            } else {
                let x0 = rect.left() + rect.width() * f0 + if i > 0 { gap / 2.0 } else { 0.0 };
                let x1 = rect.left() + rect.width() * f1 - if i + 1 < n { gap / 2.0 } else { 0.0 };
                Rect::from_x_y_ranges(x0..=x1, rect.y_range())
            }
        })
        .collect()
}

/// Thin lines between the views of a [`split_rect`] (vertical side by side, horizontal stacked).
pub fn paint_split_lines(ui: &egui::Ui, rects: &[Rect], theme: &super::Theme) {
    let stroke = egui::Stroke::new(1.0, super::theme::to_egui(theme.faint()));
    for w in rects.windows(2) {
        let (a, b) = if w[1].left() > w[0].left() + 1.0 {
            (w[1].left_top() - Vec2::new(1.0, 0.0), w[1].left_bottom() - Vec2::new(1.0, 0.0))
        } else {
            (w[1].left_top() - Vec2::new(0.0, 1.0), w[1].right_top() - Vec2::new(0.0, 1.0))
        };
        ui.painter().line_segment([a, b], stroke);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel(unit: egui::MouseWheelUnit, dy: f32, modifiers: egui::Modifiers) -> egui::Event {
        egui::Event::MouseWheel {
            unit,
            delta: Vec2::new(0.0, dy),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers,
        }
    }

    #[test]
    fn one_wheel_notch_zooms_about_twelve_percent_whatever_its_unit() {
        use egui::MouseWheelUnit::{Line, Page, Point};
        let none = egui::Modifiers::default();
        // What one notch sends: native (1 line), Firefox (3 lines), Chrome (100, 120 px), a
        // high-resolution wheel or a zoomed page (200 px), a page.
        for (unit, dy) in [(Line, 1.0), (Line, 3.0), (Point, 100.0), (Point, 120.0), (Point, 200.0), (Page, 1.0)] {
            let zoom_in = WHEEL_NOTCH_ZOOM.powf(wheel_notches(&[wheel(unit, dy, none)]));
            assert!((1.10..=1.15).contains(&zoom_in), "{unit:?} {dy}: one notch zooms by {zoom_in}");
            let zoom_out = WHEEL_NOTCH_ZOOM.powf(wheel_notches(&[wheel(unit, -dy, none)]));
            assert!((zoom_in * zoom_out - 1.0).abs() < 1e-12, "{unit:?} {dy}: out is not the inverse of in");
        }
        // Three notches stay near 1.4×, not 3.3×.
        let three = WHEEL_NOTCH_ZOOM
            .powf(wheel_notches(&std::iter::repeat_n(wheel(Point, 200.0, none), 3).collect::<Vec<_>>()));
        assert!((1.3..=1.55).contains(&three), "three notches zoom by {three}");
        // A trackpad's small deltas add up proportionally.
        let small = wheel_notches(&std::iter::repeat_n(wheel(Point, 5.0, none), 10).collect::<Vec<_>>());
        assert!((small - 1.0).abs() < 1e-6, "ten 5-point deltas are {small} notches");
        // Ctrl+wheel is egui's pinch-zoom gesture (`zoom_delta`), not counted twice.
        assert_eq!(wheel_notches(&[wheel(Point, 100.0, egui::Modifiers::CTRL)]), 0.0);
    }

    #[test]
    fn labels_keep_their_place_when_free_and_move_apart_when_not() {
        let inner = Rect::from_min_size(Pos2::ZERO, Vec2::new(400.0, 300.0));
        let size = Vec2::new(60.0, 16.0);
        let (offset, align) = (Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
        let a = place_label(Pos2::new(200.0, 150.0), offset, align, size, inner, &[]).expect("room");
        assert_eq!(a, align.anchor_size(Pos2::new(208.0, 144.0), size), "a free label is where it was asked");
        // Ten labels on (nearly) one point: all placed, none overlapping another.
        let mut placed = Vec::new();
        for k in 0..10 {
            let r = place_label(Pos2::new(200.0 + k as f32, 150.0), offset, align, size, inner, &placed).expect("room");
            assert!(inner.contains_rect(r), "{r:?} leaves the view");
            placed.push(r);
        }
        for (i, a) in placed.iter().enumerate() {
            for b in &placed[i + 1..] {
                assert!(!a.intersects(*b), "{a:?} overlaps {b:?}");
            }
        }
        // Near the edge it stays whole inside.
        let r = place_label(Pos2::new(398.0, 2.0), offset, align, size, inner, &[]).expect("room");
        assert!(inner.contains_rect(r));
        // No room at all: left out.
        let full = vec![inner.expand(10.0)];
        assert_eq!(place_label(Pos2::new(200.0, 150.0), offset, align, size, inner, &full), None);
    }

    #[test]
    fn labels_keep_off_lines_when_there_is_room_and_never_disappear_for_them() {
        let inner = Rect::from_min_size(Pos2::ZERO, Vec2::new(400.0, 300.0));
        let (offset, align, size) = (Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM, Vec2::new(60.0, 16.0));
        let anchor = Pos2::new(200.0, 150.0);
        let first = place_label(anchor, offset, align, size, inner, &[]).expect("room");
        // A line right through the first spot: the label moves off it.
        let through = |r: &Rect| r.intersects(first);
        let moved = place_label_off_lines(anchor, offset, align, size, inner, &[], &through).expect("room");
        assert!(!moved.intersects(first), "{moved:?} still on the line at {first:?}");
        // Lines everywhere: the label still goes where it would have gone.
        let everywhere = |_: &Rect| true;
        assert_eq!(place_label_off_lines(anchor, offset, align, size, inner, &[], &everywhere), Some(first));
    }

    #[test]
    fn the_line_grid_sees_a_drawn_line_but_not_at_its_labelled_end() {
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(400.0, 300.0));
        let mut draw = DrawData::new(crate::render::Camera::default(), crate::render::Color::from_srgb_hex(0xFFFFFF));
        let (a, b) = (DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0));
        draw.line(a, b, crate::render::draw::Stroke::new(crate::render::Color::from_srgb_hex(0), 2.0));
        let grid = LineGrid::new(rect, &draw);
        let size = DVec2::new(400.0, 300.0);
        let mid = draw.camera.project(DVec3::ZERO, size).expect("in view");
        let mid = Pos2::new(mid.x as f32, mid.y as f32);
        let on = Rect::from_center_size(mid, Vec2::new(20.0, 10.0));
        let far = on.translate(Vec2::new(0.0, 60.0));
        assert!(grid.crosses(&on, Pos2::new(-100.0, -100.0)), "the line under {on:?} was not seen");
        assert!(!grid.crosses(&far, Pos2::new(-100.0, -100.0)), "no line runs under {far:?}");
        assert!(!grid.crosses(&on, mid), "a label at the line's own point should not count it");
    }
}
