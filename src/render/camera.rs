//! An orbit camera around a target point. Right-handed world, y up; the camera looks down its
//! own −z. Orientation is f64 (it comes from the math core's arcball); f32 only on upload.

use glam::{DMat4, DQuat, DVec2, DVec3, DVec4};

/// Orbit camera: `world_from_camera` rotation about `target` at `distance`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Rotation taking camera axes to world axes (column vectors, active).
    pub world_from_camera: DQuat,
    /// Distance from the eye to `target`, world units (> 0).
    pub distance: f64,
    /// Point the camera orbits and looks at, world units.
    pub target: DVec3,
    /// Vertical field of view, radians.
    pub fov_y: f64,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            world_from_camera: Self::default_orientation(),
            distance: 8.0,
            target: DVec3::ZERO,
            fov_y: 35f64.to_radians(),
        }
    }
}

impl Camera {
    /// The three-quarter view every scene starts from: +x to the right and towards the viewer,
    /// +y up, +z towards the viewer on the left, looking slightly down.
    pub fn default_orientation() -> DQuat {
        DQuat::from_rotation_y(30f64.to_radians()) * DQuat::from_rotation_x(-22f64.to_radians())
    }

    /// Eye position in world units.
    pub fn eye(&self) -> DVec3 {
        self.target + self.world_from_camera * DVec3::new(0.0, 0.0, self.distance)
    }

    /// Rigid transform from world to view space (camera at the origin, looking down −z).
    pub fn view_from_world(&self) -> DMat4 {
        let world_from_view = DMat4::from_rotation_translation(self.world_from_camera, self.eye());
        world_from_view.inverse()
    }

    /// Perspective projection to wgpu clip space (depth 0..1), for `aspect` = width / height.
    pub fn clip_from_view(&self, aspect: f64) -> DMat4 {
        let aspect = if aspect.is_finite() && aspect > 1e-6 { aspect } else { 1.0 };
        let near = (self.distance * 0.05).max(1e-3);
        let far = self.distance * 10.0 + 10.0;
        // Keep the scene's unit-ish content in view in tall (portrait) viewports too.
        let fov_y = if aspect < 1.0 { 2.0 * ((self.fov_y * 0.5).tan() / aspect).atan() } else { self.fov_y };
        glam::dcamera::rh::proj::directx::perspective(fov_y.min(3.0), aspect, near, far)
    }

    /// `clip_from_view * view_from_world`.
    pub fn clip_from_world(&self, aspect: f64) -> DMat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// Projects a world point into a viewport of `size` (any unit, y down, origin top-left).
    /// `None` when the point is behind the eye or not finite.
    pub fn project(&self, world: DVec3, size: DVec2) -> Option<DVec2> {
        let clip = self.clip_from_world(size.x / size.y) * DVec4::from((world, 1.0));
        if clip.w.is_nan() || clip.w <= 1e-9 || !clip.is_finite() {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(DVec2::new((ndc.x * 0.5 + 0.5) * size.x, (0.5 - ndc.y * 0.5) * size.y))
    }
}
