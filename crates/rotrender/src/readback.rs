//! Reading a texture back to the CPU, for images saved to disk and image tests.

use egui_wgpu::wgpu;
use std::time::Duration;

/// Copies `texture` (mip 0, 8-bit RGBA or BGRA) to the CPU and waits for it: returns
/// `width × height × 4` bytes, RGBA, rows top to bottom, without wgpu's row padding.
pub fn read_texture_rgba(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<Vec<u8>, String> {
    let bgra = match texture.format() {
        wgpu::TextureFormat::Rgba8Unorm | wgpu::TextureFormat::Rgba8UnormSrgb => false,
        wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb => true,
        other => return Err(format!("cannot read back a {other:?} texture as RGBA")),
    };
    let (w, h) = (texture.width(), texture.height());
    let row = padded_row_bytes(w);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("rotrender readback"),
        size: u64::from(row) * u64::from(h),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("rotrender readback"),
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: None,
            },
        },
        wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
    );
    let submission = queue.submit(Some(encoder.finish()));
    let (tx, rx) = std::sync::mpsc::channel();
    buffer
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |r| drop(tx.send(r)));
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(submission),
            timeout: Some(Duration::from_secs(30)),
        })
        .map_err(|e| format!("the GPU did not finish: {e}"))?;
    rx.recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| format!("could not read the texture back: {e}"))?;
    let data = buffer
        .slice(..)
        .get_mapped_range()
        .map_err(|e| format!("could not read the texture back: {e}"))?;
    Ok(unpad_rows(&data, w, row, bgra))
}

/// wgpu copies whole rows of a multiple of 256 bytes ([`wgpu::COPY_BYTES_PER_ROW_ALIGNMENT`]).
fn padded_row_bytes(width: u32) -> u32 {
    (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

/// Drops each row's padding and, for BGRA, swaps red and blue.
fn unpad_rows(data: &[u8], width: u32, padded_row: u32, bgra: bool) -> Vec<u8> {
    let row = width as usize * 4;
    let mut out = Vec::with_capacity(row * data.len() / padded_row as usize);
    for line in data.chunks_exact(padded_row as usize) {
        let pixels = &line[..row];
        if bgra {
            for px in pixels.chunks_exact(4) {
                out.extend_from_slice(&[px[2], px[1], px[0], px[3]]);
            }
        } else {
            out.extend_from_slice(pixels);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_padded_to_256_bytes() {
        assert_eq!(padded_row_bytes(1), 256);
        assert_eq!(padded_row_bytes(64), 256);
        assert_eq!(padded_row_bytes(65), 512);
    }

    #[test]
    fn padding_is_dropped_and_bgra_swizzled() {
        // Two rows of three pixels (12 bytes each), padded to 256; pixel i of row y is
        // [10y+i, 100, 200, 255] as stored.
        let mut data = vec![0xEE; 512];
        for y in 0..2 {
            for i in 0..3 {
                let at = y * 256 + i * 4;
                data[at..at + 4].copy_from_slice(&[(10 * y + i) as u8, 100, 200, 255]);
            }
        }
        let rgba = unpad_rows(&data, 3, 256, false);
        assert_eq!(rgba.len(), 2 * 3 * 4, "no padding left");
        assert_eq!(
            &rgba[12..16],
            &[10, 100, 200, 255],
            "row 1 starts after row 0's 3 pixels"
        );
        let from_bgra = unpad_rows(&data, 3, 256, true);
        assert_eq!(
            &from_bgra[4..8],
            &[200, 100, 1, 255],
            "blue and red swapped"
        );
    }
}
