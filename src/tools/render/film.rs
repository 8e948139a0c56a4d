//! The image a render writes into (OpenVDB's `tools::Film`): RGBA pixels in single
//! precision, row-major from the top-left corner, and its 8-bit outputs, binary PPM and
//! PNG.
//!
//! Both outputs quantize each colour channel as OpenVDB's `Film::convertToBitBuffer`
//! does for vdb_render's `.ppm` and `.png` files: the byte `255.0f * c` truncated toward
//! zero (computed in single precision), so 0.999 gives 254 and only 1.0 gives 255. That
//! cast is undefined in C++ outside `[0, 256)`; here it saturates (below 0 and NaN give
//! 0, from 1 up give 255), the same bytes for every value vdb_render defines.
//! Alpha is not written.

use std::io::Write;
use std::path::Path;

/// A colour with alpha, each channel nominally in `[0, 1]` (OpenVDB's `Film::RGBA`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Rgba {
    /// Red.
    pub r: f32,
    /// Green.
    pub g: f32,
    /// Blue.
    pub b: f32,
    /// Alpha (opacity).
    pub a: f32,
}

impl Default for Rgba {
    /// Opaque black, OpenVDB's `RGBA()`.
    fn default() -> Self {
        Rgba::BLACK
    }
}

impl Rgba {
    /// Opaque black.
    pub const BLACK: Rgba = Rgba::new(0.0, 0.0, 0.0, 1.0);
    /// Opaque white.
    pub const WHITE: Rgba = Rgba::new(1.0, 1.0, 1.0, 1.0);

    /// A colour from its four channels.
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Rgba {
        Rgba { r, g, b, a }
    }

    /// An opaque colour from double-precision channels, each rounded to single.
    pub fn from_f64(r: f64, g: f64, b: f64) -> Rgba {
        Rgba::new(r as f32, g as f32, b as f32, 1.0)
    }

    /// The 8-bit red, green and blue channels, as vdb_render writes them (see the module
    /// documentation).
    pub fn to_rgb8(self) -> [u8; 3] {
        [quantize(self.r), quantize(self.g), quantize(self.b)]
    }
}

impl std::ops::Mul<f32> for Rgba {
    type Output = Rgba;
    /// The colour channels scaled by `s`, opaque (OpenVDB's `RGBA * scale`).
    fn mul(self, s: f32) -> Rgba {
        Rgba::new(self.r * s, self.g * s, self.b * s, 1.0)
    }
}

impl std::ops::Mul for Rgba {
    type Output = Rgba;
    /// The channel-wise product of the colours, opaque (OpenVDB's `RGBA * RGBA`).
    fn mul(self, o: Rgba) -> Rgba {
        Rgba::new(self.r * o.r, self.g * o.g, self.b * o.b, 1.0)
    }
}

impl std::ops::AddAssign for Rgba {
    /// Adds every channel, alpha too (OpenVDB's `RGBA += RGBA`).
    fn add_assign(&mut self, o: Rgba) {
        self.r += o.r;
        self.g += o.g;
        self.b += o.b;
        self.a += o.a;
    }
}

/// `255 * c` truncated to a byte, as OpenVDB's `convertToBitBuffer` (saturating).
#[inline]
pub fn quantize(c: f32) -> u8 {
    (255.0f32 * c) as u8
}

/// Why an image could not be written.
#[derive(Debug)]
pub enum ImageError {
    /// The file name ends in neither `.png` nor `.ppm`.
    UnsupportedFormat(String),
    /// Writing failed.
    Io(std::io::Error),
    /// The PNG encoder failed.
    Png(png::EncodingError),
}

impl std::fmt::Display for ImageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ImageError::UnsupportedFormat(name) => {
                write!(
                    f,
                    "unsupported image format {name:?}: expected .png or .ppm"
                )
            }
            ImageError::Io(e) => write!(f, "{e}"),
            ImageError::Png(e) => write!(f, "PNG encoder: {e}"),
        }
    }
}

impl std::error::Error for ImageError {}

impl From<std::io::Error> for ImageError {
    fn from(e: std::io::Error) -> Self {
        ImageError::Io(e)
    }
}

impl From<png::EncodingError> for ImageError {
    fn from(e: png::EncodingError) -> Self {
        ImageError::Png(e)
    }
}

/// The file formats a [`Film`] is saved as.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum ImageFormat {
    /// PNG, 8-bit RGB.
    Png,
    /// Binary PPM (P6), 8-bit RGB.
    Ppm,
}

impl ImageFormat {
    /// The format a file name asks for by its extension (`.png` or `.ppm`, any case).
    pub fn from_path(path: &Path) -> Result<ImageFormat, ImageError> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext.eq_ignore_ascii_case("png") {
            Ok(ImageFormat::Png)
        } else if ext.eq_ignore_ascii_case("ppm") {
            Ok(ImageFormat::Ppm)
        } else {
            Err(ImageError::UnsupportedFormat(path.display().to_string()))
        }
    }
}

/// A `width x height` image of [`Rgba`] pixels, row-major from the top-left corner.
#[derive(Clone, PartialEq, Debug)]
pub struct Film {
    width: usize,
    height: usize,
    pixels: Vec<Rgba>,
}

impl Film {
    /// A film of opaque black pixels (OpenVDB's `Film(width, height)`).
    ///
    /// # Panics
    /// If `width * height` overflows.
    pub fn new(width: usize, height: usize) -> Film {
        Film::filled(width, height, Rgba::BLACK)
    }

    /// A film with every pixel `bg`.
    ///
    /// # Panics
    /// If `width * height` overflows.
    pub fn filled(width: usize, height: usize, bg: Rgba) -> Film {
        let n = width.checked_mul(height).expect("film size overflows");
        Film {
            width,
            height,
            pixels: vec![bg; n],
        }
    }

    /// Pixels per row.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The pixel in column `i`, row `j` (row 0 at the top).
    pub fn pixel(&self, i: usize, j: usize) -> Rgba {
        assert!(i < self.width && j < self.height, "pixel out of range");
        self.pixels[i + j * self.width]
    }

    /// The pixel in column `i`, row `j`, for writing.
    pub fn pixel_mut(&mut self, i: usize, j: usize) -> &mut Rgba {
        assert!(i < self.width && j < self.height, "pixel out of range");
        &mut self.pixels[i + j * self.width]
    }

    /// Every pixel, row-major.
    pub fn pixels(&self) -> &[Rgba] {
        &self.pixels
    }

    /// Every pixel, row-major, for writing (renderers split it into rows).
    pub fn pixels_mut(&mut self) -> &mut [Rgba] {
        &mut self.pixels
    }

    /// The image as 8-bit RGB, row-major, 3 bytes a pixel (vdb_render's quantization).
    pub fn to_rgb8(&self) -> Vec<u8> {
        self.pixels.iter().flat_map(|p| p.to_rgb8()).collect()
    }

    /// Writes the image as binary PPM: the three header lines `P6`, `width height` and
    /// `255`, then the RGB bytes (the format is simple enough to need no crate).
    pub fn write_ppm(&self, mut out: impl Write) -> std::io::Result<()> {
        write!(out, "P6\n{} {}\n255\n", self.width, self.height)?;
        out.write_all(&self.to_rgb8())?;
        out.flush()
    }

    /// Writes the image as an 8-bit RGB PNG (the `png` crate's encoder).
    pub fn write_png(&self, out: impl Write) -> Result<(), ImageError> {
        let too_big = || {
            ImageError::Io(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "image too large for PNG",
            ))
        };
        let w = u32::try_from(self.width).map_err(|_| too_big())?;
        let h = u32::try_from(self.height).map_err(|_| too_big())?;
        let mut enc = png::Encoder::new(out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header()?;
        writer.write_image_data(&self.to_rgb8())?;
        writer.finish()?;
        Ok(())
    }

    /// Saves the image to `path` as PNG or PPM, by its extension.
    pub fn save(&self, path: &Path) -> Result<(), ImageError> {
        let format = ImageFormat::from_path(path)?;
        let file = std::io::BufWriter::new(std::fs::File::create(path)?);
        match format {
            ImageFormat::Png => self.write_png(file),
            ImageFormat::Ppm => Ok(self.write_ppm(file)?),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantization_truncates_as_vdb_render() {
        assert_eq!(quantize(0.0), 0);
        assert_eq!(quantize(1.0), 255);
        assert_eq!(quantize(0.999), 254);
        assert_eq!(quantize(0.5), 127);
        assert_eq!(quantize(2.0 / 255.0), 2);
        assert_eq!(quantize(-0.5), 0);
        assert_eq!(quantize(7.0), 255);
        assert_eq!(quantize(f32::NAN), 0);
    }

    #[test]
    fn ppm_is_a_three_line_header_and_rgb_bytes() {
        let mut film = Film::new(2, 1);
        *film.pixel_mut(1, 0) = Rgba::new(1.0, 0.5, 0.0, 1.0);
        let mut bytes = Vec::new();
        film.write_ppm(&mut bytes).unwrap();
        assert_eq!(bytes, b"P6\n2 1\n255\n\0\0\0\xff\x7f\0");
    }

    #[test]
    fn png_round_trips_through_the_decoder() {
        let mut film = Film::new(3, 2);
        *film.pixel_mut(2, 1) = Rgba::new(0.25, 1.0, 0.75, 1.0);
        let mut bytes = Vec::new();
        film.write_png(&mut bytes).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (3, 2));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buf[..info.buffer_size()], film.to_rgb8().as_slice());
        assert_eq!(&buf[15..18], &[63, 255, 191]);
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a.PNG")).unwrap(),
            ImageFormat::Png
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("dir/b.ppm")).unwrap(),
            ImageFormat::Ppm
        );
        assert!(ImageFormat::from_path(Path::new("c.exr")).is_err());
        assert!(ImageFormat::from_path(Path::new("png")).is_err());
    }
}
