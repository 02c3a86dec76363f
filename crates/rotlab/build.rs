//! Writes egui's two text fonts, Ubuntu Light and Hack, without the parts an unhinted renderer
//! never reads, for `src/fonts.rs` to embed.
//!
//! rotlab draws every glyph unhinted (`fonts::install`), so the TrueType hinting, the
//! instructions in each glyph and the programs and tables they run with (`fpgm`, `prep`,
//! `cvt `, ttfautohint's `TTFA`) and the sizes hinting produced (`hdmx`, `VDMX`, `LTSH`), is
//! dead weight: 40 % of Hack and 58 % of Ubuntu Light. Their glyph names (`post`) go too;
//! nothing in egui looks a glyph up by name. Hack shrinks from 309 to 169 kB and Ubuntu Light
//! from 362 to 153 kB (docs/decisions.md, "Fonts"). Outlines, metrics, character map, kerning
//! (`GPOS`), substitutions and the copyright and licence strings (`name`) are copied
//! unchanged, which `tests/app/fonts.rs` checks glyph by glyph. Both licences allow a modified
//! copy: Hack's (MIT, and Bitstream Vera's for the glyphs it derives from) under a name
//! without "Bitstream" or "Vera", the Ubuntu Font Licence with the licence kept; the names
//! stay "Hack" and "Ubuntu".

use std::{env, fs, path::PathBuf};

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    for (file, font) in [
        (
            "Hack-Regular-unhinted.ttf",
            epaint_default_fonts::HACK_REGULAR,
        ),
        (
            "Ubuntu-Light-unhinted.ttf",
            epaint_default_fonts::UBUNTU_LIGHT,
        ),
    ] {
        let unhinted = without_hinting(font)
            .unwrap_or_else(|why| panic!("egui's font for {file} could not be read: {why}"));
        fs::write(out.join(file), unhinted).expect("OUT_DIR is writable");
    }
    println!("cargo::rerun-if-changed=build.rs");
}

/// A font table: its tag and its bytes.
type Table = ([u8; 4], Vec<u8>);

/// Tables that only hinting reads, and the digital signature that no longer matches a changed
/// file.
const DROPPED_TABLES: [&[u8; 4]; 8] = [
    b"fpgm", b"prep", b"cvt ", b"TTFA", b"hdmx", b"VDMX", b"LTSH", b"DSIG",
];

/// A TrueType font file with every simple glyph's instructions removed, the tables in
/// [`DROPPED_TABLES`] left out, `post` cut to its format-3 header (no glyph names), and the
/// table directory, `loca` and the checksums written anew.
fn without_hinting(font: &[u8]) -> Result<Vec<u8>, String> {
    let mut tables = read_tables(font)?;
    let table = |tables: &[Table], tag: &[u8; 4]| {
        tables
            .iter()
            .position(|(t, _)| t == tag)
            .ok_or_else(|| format!("no {} table", String::from_utf8_lossy(tag)))
    };
    let head = table(&tables, b"head")?;
    let maxp = table(&tables, b"maxp")?;
    let loca = table(&tables, b"loca")?;
    let glyf = table(&tables, b"glyf")?;
    let post = table(&tables, b"post")?;

    let long_offsets = u16_at(&tables[head].1, 50)? == 1;
    let glyph_count = usize::from(u16_at(&tables[maxp].1, 4)?);
    let offsets = (0..=glyph_count)
        .map(|i| {
            if long_offsets {
                u32_at(&tables[loca].1, 4 * i).map(|o| o as usize)
            } else {
                u16_at(&tables[loca].1, 2 * i).map(|o| 2 * usize::from(o))
            }
        })
        .collect::<Result<Vec<_>, _>>()?;

    let old_glyf = &tables[glyf].1;
    let mut new_glyf = Vec::with_capacity(old_glyf.len());
    let mut new_offsets = Vec::with_capacity(offsets.len());
    // `loca` in its short form counts in 2-byte words; the long form keeps 4-byte alignment.
    let align = if long_offsets { 4 } else { 2 };
    for window in offsets.windows(2) {
        new_offsets.push(new_glyf.len());
        let glyph = old_glyf
            .get(window[0]..window[1].max(window[0]))
            .ok_or("a glyph lies outside glyf")?;
        new_glyf.extend(glyph_without_instructions(glyph)?);
        new_glyf.resize(new_glyf.len().next_multiple_of(align), 0);
    }
    new_offsets.push(new_glyf.len());
    if !long_offsets && new_glyf.len() / 2 > usize::from(u16::MAX) {
        return Err("glyf grew past the short loca's reach".into());
    }
    tables[loca].1 = new_offsets
        .iter()
        .flat_map(|&o| {
            if long_offsets {
                (o as u32).to_be_bytes().to_vec()
            } else {
                ((o / 2) as u16).to_be_bytes().to_vec()
            }
        })
        .collect();
    tables[glyf].1 = new_glyf;

    // maxSizeOfInstructions: there are none now.
    tables[maxp]
        .1
        .get_mut(26..28)
        .ok_or("maxp is short")?
        .fill(0);
    let post_header = tables[post].1.get(..32).ok_or("post is short")?;
    tables[post].1 = [&0x0003_0000u32.to_be_bytes()[..], &post_header[4..]].concat();

    tables.retain(|(tag, _)| !DROPPED_TABLES.contains(&tag));
    write_font(u32_at(font, 0)?, tables)
}

/// One glyph's `glyf` record with its instructions left out. An empty glyph (a space) is
/// copied as it is.
fn glyph_without_instructions(glyph: &[u8]) -> Result<Vec<u8>, String> {
    if glyph.is_empty() {
        return Ok(Vec::new());
    }
    if (u16_at(glyph, 0)? as i16) < 0 {
        return composite_without_instructions(glyph);
    }
    let contours = usize::from(u16_at(glyph, 0)?);
    // header (10 bytes), endPtsOfContours, instructionLength, instructions, flags and points
    let at = 10 + 2 * contours;
    let length = usize::from(u16_at(glyph, at)?);
    let rest = glyph
        .get(at + 2 + length..)
        .ok_or("instructions run past the glyph")?;
    Ok([&glyph[..at], &[0, 0][..], rest].concat())
}

/// A composite glyph (one made of others: accented letters) without the instructions after
/// its last component: that component's WE_HAVE_INSTRUCTIONS flag cleared, and the
/// instruction length and bytes that follow it left out.
fn composite_without_instructions(glyph: &[u8]) -> Result<Vec<u8>, String> {
    const ARGS_ARE_WORDS: u16 = 0x0001;
    const A_SCALE: u16 = 0x0008;
    const MORE_COMPONENTS: u16 = 0x0020;
    const AN_X_AND_Y_SCALE: u16 = 0x0040;
    const A_TWO_BY_TWO: u16 = 0x0080;
    const WE_HAVE_INSTRUCTIONS: u16 = 0x0100;
    let mut out = glyph.get(..10).ok_or("a short glyph header")?.to_vec();
    let mut at = 10;
    loop {
        let flags = u16_at(glyph, at)?;
        let args = if flags & ARGS_ARE_WORDS != 0 { 4 } else { 2 };
        let transform = if flags & A_SCALE != 0 {
            2
        } else if flags & AN_X_AND_Y_SCALE != 0 {
            4
        } else if flags & A_TWO_BY_TWO != 0 {
            8
        } else {
            0
        };
        // flags, glyph index, arguments, transform
        let end = at + 4 + args + transform;
        let component = glyph
            .get(at..end)
            .ok_or("a component runs past the glyph")?;
        out.extend((flags & !WE_HAVE_INSTRUCTIONS).to_be_bytes());
        out.extend(&component[2..]);
        at = end;
        if flags & MORE_COMPONENTS == 0 {
            return Ok(out);
        }
    }
}

/// The tables of a TrueType file, in directory order, each as its own bytes.
fn read_tables(font: &[u8]) -> Result<Vec<Table>, String> {
    let count = usize::from(u16_at(font, 4)?);
    (0..count)
        .map(|i| {
            let record = 12 + 16 * i;
            let tag: [u8; 4] = font
                .get(record..record + 4)
                .ok_or("directory is short")?
                .try_into()
                .expect("four bytes");
            let offset = u32_at(font, record + 8)? as usize;
            let length = u32_at(font, record + 12)? as usize;
            let data = font
                .get(offset..offset + length)
                .ok_or("a table lies outside the file")?;
            Ok((tag, data.to_vec()))
        })
        .collect()
}

/// A TrueType file of `tables`: directory sorted by tag, each table 4-byte aligned with its
/// checksum, and `head.checkSumAdjustment` set so the whole file sums to 0xB1B0AFBA.
fn write_font(sfnt_version: u32, mut tables: Vec<Table>) -> Result<Vec<u8>, String> {
    tables.sort_by_key(|(tag, _)| *tag);
    let count = tables.len() as u16;
    let power = 1u16 << (15 - count.leading_zeros());
    let mut file = Vec::new();
    file.extend(sfnt_version.to_be_bytes());
    for field in [
        count,
        power * 16,
        power.trailing_zeros() as u16,
        count * 16 - power * 16,
    ] {
        file.extend(field.to_be_bytes());
    }
    let mut offset = 12 + 16 * tables.len();
    let mut head_at = None;
    for (tag, data) in &mut tables {
        if tag == b"head" {
            data.get_mut(8..12).ok_or("head is short")?.fill(0);
            head_at = Some(offset);
        }
        file.extend(*tag);
        file.extend(checksum(data).to_be_bytes());
        file.extend((offset as u32).to_be_bytes());
        file.extend((data.len() as u32).to_be_bytes());
        offset += data.len().next_multiple_of(4);
    }
    for (_, data) in &tables {
        file.extend(data);
        file.resize(file.len().next_multiple_of(4), 0);
    }
    let head_at = head_at.ok_or("no head table")?;
    let adjustment = 0xB1B0_AFBAu32.wrapping_sub(checksum(&file));
    file[head_at + 8..head_at + 12].copy_from_slice(&adjustment.to_be_bytes());
    Ok(file)
}

/// The OpenType table checksum: the sum of big-endian u32s, the last one zero-padded.
fn checksum(data: &[u8]) -> u32 {
    data.chunks(4).fold(0u32, |sum, chunk| {
        let mut word = [0; 4];
        word[..chunk.len()].copy_from_slice(chunk);
        sum.wrapping_add(u32::from_be_bytes(word))
    })
}

fn u16_at(data: &[u8], at: usize) -> Result<u16, String> {
    data.get(at..at + 2)
        .map(|b| u16::from_be_bytes([b[0], b[1]]))
        .ok_or_else(|| format!("no u16 at byte {at}"))
}

fn u32_at(data: &[u8], at: usize) -> Result<u32, String> {
    data.get(at..at + 4)
        .map(|b| u32::from_be_bytes([b[0], b[1], b[2], b[3]]))
        .ok_or_else(|| format!("no u32 at byte {at}"))
}
