//! Texture read-back that works on every backend: native callers poll the device until it is
//! done; the web's event loop resolves the mapping by itself, so callers check each frame.

use super::RenderError;
use std::sync::{Arc, Mutex};

/// A texture copy on its way to the CPU.
pub struct Readback {
    buffer: wgpu::Buffer,
    width: u32,
    height: u32,
    padded_row: u32,
    done: Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>,
}

impl Readback {
    /// Copies an RGBA8 (or sRGB RGBA8) 2-D `texture` into a mappable buffer and asks for it.
    pub fn start(device: &wgpu::Device, queue: &wgpu::Queue, texture: &wgpu::Texture) -> Self {
        let (width, height) = (texture.width(), texture.height());
        let row = width * 4;
        let padded_row = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("read back"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        queue.submit([encoder.finish()]);
        let done = Arc::new(Mutex::new(None));
        let slot = done.clone();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(r);
            }
        });
        Self { buffer, width, height, padded_row, done }
    }

    /// The pixels (tightly packed rows) once the GPU is done; `None` while still waiting.
    pub fn try_take(&self) -> Option<Result<Vec<u8>, RenderError>> {
        let state = self.done.lock().ok()?.clone()?;
        Some(state.map_err(|e| RenderError::Readback(e.to_string())).and_then(|()| {
            let slice = self.buffer.slice(..);
            let data = slice.get_mapped_range().map_err(|e| RenderError::Readback(format!("mapping: {e:?}")))?;
            let row = (self.width * 4) as usize;
            let mut out = Vec::with_capacity(row * self.height as usize);
            for y in 0..self.height as usize {
                let start = y * self.padded_row as usize;
                out.extend_from_slice(&data[start..start + row]);
            }
            drop(data);
            self.buffer.unmap();
            Ok(out)
        }))
    }

    /// Size in pixels.
    pub fn size(&self) -> [u32; 2] {
        [self.width, self.height]
    }
}

/// Encodes tightly packed sRGB RGBA8 pixels as PNG bytes (not in the wasm: the browser encodes
/// its exports, see `Host::save_png`).
#[cfg(not(target_arch = "wasm32"))]
pub fn encode_png(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, RenderError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut w = enc.write_header().map_err(|e| RenderError::Png(format!("header: {e}")))?;
        w.write_image_data(rgba).map_err(|e| RenderError::Png(format!("data: {e}")))?;
    }
    Ok(out)
}
