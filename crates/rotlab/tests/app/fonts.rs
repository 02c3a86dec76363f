//! The fonts rotlab installs (src/fonts.rs) against egui's own: the Hack and Ubuntu Light that
//! build.rs writes without hinting must draw exactly as egui's files do unhinted, and
//! everything else must be egui's default. skrifa, the font reader epaint draws with, reads
//! both files.

use rotlab::fonts::{definitions, HACK_UNHINTED, UBUNTU_LIGHT_UNHINTED};
use skrifa::{
    instance::{LocationRef, Size},
    outline::{DrawSettings, OutlinePen},
    raw::{tables::glyf::Glyph, TableProvider},
    FontRef, GlyphId, MetadataProvider, Tag,
};

const EGUI_HACK: &[u8] = epaint_default_fonts::HACK_REGULAR;
const EGUI_UBUNTU_LIGHT: &[u8] = epaint_default_fonts::UBUNTU_LIGHT;

/// Each font rotlab ships without hinting: its name, rotlab's file, egui's, and about how many
/// glyphs egui's has (Hack about 1,570, Ubuntu Light 1,261).
const UNHINTED: [(&str, &[u8], &[u8], u32); 2] = [
    ("Hack", HACK_UNHINTED, EGUI_HACK, 1500),
    (
        "Ubuntu-Light",
        UBUNTU_LIGHT_UNHINTED,
        EGUI_UBUNTU_LIGHT,
        1200,
    ),
];

/// A glyph's outline as the pen strokes it, in font units.
#[derive(Debug, Default, PartialEq)]
struct Strokes(Vec<(char, [f32; 6])>);

impl OutlinePen for Strokes {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.push(('M', [x, y, 0.0, 0.0, 0.0, 0.0]));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.push(('L', [x, y, 0.0, 0.0, 0.0, 0.0]));
    }
    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        self.0.push(('Q', [cx0, cy0, x, y, 0.0, 0.0]));
    }
    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        self.0.push(('C', [cx0, cy0, cx1, cy1, x, y]));
    }
    fn close(&mut self) {
        self.0.push(('Z', [0.0; 6]));
    }
}

fn read(font: &[u8]) -> FontRef<'_> {
    FontRef::new(font).expect("a TrueType font")
}

fn glyph_count(font: &FontRef<'_>) -> u32 {
    u32::from(font.maxp().expect("maxp").num_glyphs())
}

#[test]
fn each_unhinted_font_draws_every_glyph_as_eguis() {
    for (font, ours, eguis, glyphs) in UNHINTED {
        draws_as_eguis(font, &read(ours), &read(eguis), glyphs);
    }
}

fn draws_as_eguis(font: &str, ours: &FontRef<'_>, eguis: &FontRef<'_>, glyphs: u32) {
    assert_eq!(glyph_count(ours), glyph_count(eguis), "{font}");
    assert!(
        glyph_count(ours) > glyphs,
        "{font} has more than {glyphs} glyphs"
    );

    let settings = || DrawSettings::unhinted(Size::unscaled(), LocationRef::default());
    let (our_metrics, egui_metrics) = (
        ours.glyph_metrics(Size::unscaled(), LocationRef::default()),
        eguis.glyph_metrics(Size::unscaled(), LocationRef::default()),
    );
    let mut drawn = 0;
    for id in (0..glyph_count(ours)).map(GlyphId::new) {
        let stroke = |font: &FontRef<'_>| {
            let mut strokes = Strokes::default();
            let glyph = font
                .outline_glyphs()
                .get(id)
                .expect("every glyph id has an outline");
            glyph
                .draw(settings(), &mut strokes)
                .expect("the glyph draws");
            strokes
        };
        let strokes = stroke(ours);
        assert_eq!(
            strokes,
            stroke(eguis),
            "{font}: glyph {id:?}'s outline differs"
        );
        assert_eq!(
            our_metrics.advance_width(id),
            egui_metrics.advance_width(id),
            "{font}: glyph {id:?}"
        );
        assert_eq!(
            our_metrics.bounds(id),
            egui_metrics.bounds(id),
            "{font}: glyph {id:?}"
        );
        drawn += usize::from(!strokes.0.is_empty());
    }
    assert!(
        drawn * 10 > glyphs as usize * 9,
        "{font}: only {drawn} glyphs had an outline"
    );

    let mappings = |font: &FontRef<'_>| font.charmap().mappings().collect::<Vec<_>>();
    assert_eq!(mappings(ours), mappings(eguis), "{font}");
    assert_eq!(
        ours.metrics(Size::new(14.0), LocationRef::default()),
        eguis.metrics(Size::new(14.0), LocationRef::default())
    );
    let name = |font: &FontRef<'_>| font.name().expect("name").string_data().as_bytes().to_vec();
    assert_eq!(
        name(ours),
        name(eguis),
        "{font}: the copyright and licence strings are kept"
    );
    // Kerning and ligatures: copied unchanged.
    for tag in [b"GSUB", b"GPOS", b"cmap", b"hmtx", b"OS/2", b"hhea"] {
        let tag = Tag::new(tag);
        assert_eq!(
            ours.table_data(tag).map(|d| d.as_bytes().to_vec()),
            eguis.table_data(tag).map(|d| d.as_bytes().to_vec()),
            "{font}: {tag}"
        );
    }
}

#[test]
fn no_hinting_is_left() {
    for (font, ours, eguis, _) in UNHINTED {
        no_hinting_left(font, &read(ours), &read(eguis));
    }
}

fn no_hinting_left(font: &str, ours: &FontRef<'_>, eguis: &FontRef<'_>) {
    let instructions = |font: &FontRef<'_>| {
        let (loca, glyf) = (font.loca(None).expect("loca"), font.glyf().expect("glyf"));
        (0..glyph_count(font))
            .map(
                |id| match loca.get_glyf(GlyphId::new(id), &glyf).expect("a glyph") {
                    Some(Glyph::Simple(glyph)) => glyph.instructions().len(),
                    Some(Glyph::Composite(glyph)) => glyph.instructions().map_or(0, <[u8]>::len),
                    None => 0,
                },
            )
            .sum::<usize>()
    };
    assert!(
        instructions(eguis) > 100_000,
        "egui's {font} is hinted: the check would prove nothing"
    );
    assert_eq!(instructions(ours), 0, "{font}");
    // The hinting programs: in egui's files, in neither of ours.
    for tag in [b"fpgm", b"prep", b"cvt "] {
        assert!(
            eguis.table_data(Tag::new(tag)).is_some(),
            "egui's {font} has {tag:?}"
        );
    }
    for tag in [
        b"fpgm", b"prep", b"cvt ", b"TTFA", b"hdmx", b"VDMX", b"LTSH", b"DSIG",
    ] {
        assert!(
            ours.table_data(Tag::new(tag)).is_none(),
            "{font}: {tag:?} is left"
        );
    }
    assert_eq!(
        ours.post().expect("post").version(),
        skrifa::raw::types::Version16Dot16::new(3, 0),
        "{font}"
    );
    assert_eq!(
        ours.maxp().expect("maxp").max_size_of_instructions(),
        Some(0),
        "{font}"
    );
}

/// The OpenType checksum, computed here again: big-endian u32s summed, the last zero-padded.
fn checksum(bytes: &[u8]) -> u32 {
    bytes.chunks(4).fold(0u32, |sum, chunk| {
        let mut word = [0u8; 4];
        word[..chunk.len()].copy_from_slice(chunk);
        sum.wrapping_add(u32::from_be_bytes(word))
    })
}

#[test]
fn each_unhinted_font_has_true_checksums_and_a_sorted_directory() {
    for (name, bytes, ..) in UNHINTED {
        let font = read(bytes);
        let records = font.table_directory.table_records();
        let tags: Vec<Tag> = records.iter().map(|r| r.tag()).collect();
        assert!(
            tags.windows(2).all(|w| w[0] < w[1]),
            "{name}: tags sorted for binary search: {tags:?}"
        );
        for record in records {
            let start = record.offset() as usize;
            assert_eq!(start % 4, 0, "{name}: {} is 4-byte aligned", record.tag());
            let mut data = bytes[start..start + record.length() as usize].to_vec();
            if record.tag() == Tag::new(b"head") {
                data[8..12].fill(0); // the checksum of head counts checkSumAdjustment as zero
            }
            assert_eq!(
                checksum(&data),
                record.checksum(),
                "{name}: {}",
                record.tag()
            );
        }
        assert_eq!(
            checksum(bytes),
            0xB1B0_AFBA,
            "{name}: head.checkSumAdjustment"
        );
    }
}

fn bytes(data: &egui::FontData) -> &[u8] {
    (*data.font).as_ref()
}

#[test]
fn rotlab_installs_eguis_default_fonts_unhinted_and_hack_as_a_fallback() {
    let mut expected = egui::FontDefinitions::default();
    assert!(
        expected.font_data.contains_key("Hack"),
        "egui's default_fonts is on in tests (Cargo.toml)"
    );
    for (name, ours, eguis, _) in UNHINTED {
        let font = expected.font_data.get_mut(name).expect("egui has the font");
        assert!(
            bytes(font) == eguis,
            "egui's default {name} is the hinted file"
        );
        *font = std::sync::Arc::new(egui::FontData::from_static(ours));
    }
    expected
        .families
        .get_mut(&egui::FontFamily::Proportional)
        .expect("a proportional family")
        .push("Hack".to_owned());

    let ours = definitions();
    assert_eq!(ours.families, expected.families);
    assert_eq!(
        ours.font_data.keys().collect::<Vec<_>>(),
        expected.font_data.keys().collect::<Vec<_>>()
    );
    for (name, data) in &ours.font_data {
        let egui = &expected.font_data[name];
        assert!(bytes(data) == bytes(egui), "{name}'s bytes");
        assert_eq!(
            (data.index, &data.tweak),
            (egui.index, &egui.tweak),
            "{name}"
        );
    }
}
