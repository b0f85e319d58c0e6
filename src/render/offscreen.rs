//! Headless GPU access for PNG output and tests: a device without a window (lavapipe in CI),
//! and texture read-back.

use super::RenderError;

/// A device and queue with no surface.
pub struct HeadlessGpu {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

impl HeadlessGpu {
    /// Any adapter, software ones included: `WGPU_BACKEND` (vulkan, gl, …) selects the backend,
    /// else Vulkan then GL. Errors say what to install when no adapter exists.
    pub fn new() -> Result<Self, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN | wgpu::Backends::GL | wgpu::Backends::METAL | wgpu::Backends::DX12;
        let instance = wgpu::Instance::new(desc.with_env());
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::None,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("rotlab headless"),
            required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::DeviceLost(format!("could not open the device: {e}")))?;
        Ok(Self { instance, adapter, device, queue })
    }

    /// A one-line description, e.g. `llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)`.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?})", info.name, info.backend)
    }

    /// Reads an RGBA8 (or sRGB RGBA8) 2-D texture back as tightly packed rows (blocking).
    pub fn read_rgba8(&self, texture: &wgpu::Texture) -> Result<Vec<u8>, RenderError> {
        let rb = super::readback::Readback::start(&self.device, &self.queue, texture);
        self.wait()?;
        rb.try_take().unwrap_or_else(|| Err(RenderError::Readback("the copy did not finish".to_owned())))
    }

    /// Blocks until the GPU has finished all submitted work.
    pub fn wait(&self) -> Result<(), RenderError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(drop)
            .map_err(|e| RenderError::DeviceLost(format!("wait failed: {e}")))
    }
}

/// Writes tightly packed sRGB RGBA8 pixels as a PNG file.
pub fn write_png(path: &std::path::Path, width: u32, height: u32, rgba: &[u8]) -> Result<(), RenderError> {
    let bytes = super::readback::encode_png(width, height, rgba)?;
    std::fs::write(path, bytes).map_err(|e| RenderError::io(format_args!("write {}", path.display()), e))
}

/// Reads a PNG as tightly packed RGBA8 pixels, for golden-image comparison.
pub fn read_png(path: &std::path::Path) -> Result<(u32, u32, Vec<u8>), RenderError> {
    let file = std::fs::File::open(path).map_err(|e| RenderError::io(format_args!("read {}", path.display()), e))?;
    let png_error = |e: &dyn std::fmt::Display| RenderError::Png(format!("{}: {e}", path.display()));
    let mut dec = png::Decoder::new(std::io::BufReader::new(file));
    dec.set_transformations(png::Transformations::EXPAND | png::Transformations::ALPHA);
    let mut reader = dec.read_info().map_err(|e| png_error(&e))?;
    let size = reader.output_buffer_size().ok_or_else(|| png_error(&"image too large"))?;
    let mut buf = vec![0; size];
    let info = reader.next_frame(&mut buf).map_err(|e| png_error(&e))?;
    buf.truncate(info.buffer_size());
    if info.color_type != png::ColorType::Rgba {
        return Err(png_error(&format_args!("expected RGBA, got {:?}", info.color_type)));
    }
    Ok((info.width, info.height, buf))
}
