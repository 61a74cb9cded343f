//! A canvas as a one-page PDF, written with `pdf-writer`: text in the figure's own fonts
//! (Ubuntu Light and Hack, subset to the glyphs used with `subsetter` and embedded as CID
//! fonts with a ToUnicode map, so the text is vector, searchable and copies as written), lines
//! and frames as filled rectangles, each image as a Flate-compressed RGB image shown pixel for
//! pixel, and the figure's settings in the document information as readable text.
//!
//! One canvas pixel is 0.75 pt (96 pixels to the inch), so a figure opens at the size it has
//! on screen and scales in LaTeX like any vector figure.

use super::{Canvas, Mark, clean, text_origin};
use crate::raster::text::{
    FONT_FILES, advance_units, ascent, em_px, font_metrics, line_height, placed_glyphs, text_width,
};
use image::RgbImage;
use pdf_writer::types::{CidFontType, FontFlags, SystemInfo, UnicodeCmap};
use pdf_writer::{Content, Filter, Finish, Name, Pdf, Rect, Ref, Str, TextStr};
use std::collections::BTreeMap;
use std::io;
use subsetter::GlyphRemapper;

/// Points per canvas pixel.
const PT: f32 = 0.75;

/// The canvas as PDF bytes: `title` as the document's title, each `(key, value)` of
/// `entries` as a custom entry of the document information (and all of them, one per line, as
/// its subject).
pub fn to_pdf(canvas: &Canvas, title: &str, entries: &[(String, String)]) -> io::Result<Vec<u8>> {
    let mut ids = Ids(0);
    let mut pdf = Pdf::new();
    let (catalog, pages, page, content_id, info) =
        (ids.next(), ids.next(), ids.next(), ids.next(), ids.next());
    pdf.catalog(catalog).pages(pages);
    pdf.pages(pages).kids([page]).count(1);

    let fonts = Fonts::collect(canvas);
    let font_refs: Vec<Ref> = fonts.used.iter().map(|_| ids.next()).collect();
    let image_refs: Vec<Ref> = images(canvas).map(|_| ids.next()).collect();

    let (w, h) = (canvas.width as f32, canvas.height as f32);
    let mut page_writer = pdf.page(page);
    page_writer
        .media_box(Rect::new(0.0, 0.0, w * PT, h * PT))
        .parent(pages)
        .contents(content_id);
    let mut resources = page_writer.resources();
    let mut font_dict = resources.fonts();
    for (k, r) in font_refs.iter().enumerate() {
        font_dict.pair(Name(format!("F{k}").as_bytes()), *r);
    }
    font_dict.finish();
    let mut x_objects = resources.x_objects();
    for (k, r) in image_refs.iter().enumerate() {
        x_objects.pair(Name(format!("Im{k}").as_bytes()), *r);
    }
    x_objects.finish();
    resources.finish();
    page_writer.finish();

    for (k, (font, remapper)) in fonts.used.iter().enumerate() {
        let chars = fonts.chars_of(*font, remapper);
        write_font(&mut pdf, &mut ids, font_refs[k], (*font, remapper), &chars)?;
    }
    for (image, r) in images(canvas).zip(&image_refs) {
        let data = zlib(image.as_raw());
        let mut x = pdf.image_xobject(*r, &data);
        x.filter(Filter::FlateDecode);
        x.width(image.width() as i32);
        x.height(image.height() as i32);
        x.bits_per_component(8);
        x.color_space().device_rgb();
        x.finish();
    }

    let content = draw(canvas, &fonts);
    pdf.stream(content_id, &content.finish());

    let mut doc = pdf.document_info(info);
    doc.title(TextStr(&clean(title)));
    let subject: Vec<String> = entries
        .iter()
        .filter(|(k, _)| k != "Title")
        .map(|(k, v)| format!("{k}: {}", clean(v)))
        .collect();
    doc.subject(TextStr(&subject.join("\n")));
    if let Some((_, software)) = entries.iter().find(|(k, _)| k == "Software") {
        doc.creator(TextStr(software));
    }
    for (k, v) in entries {
        if k.bytes().all(|b| b.is_ascii_alphanumeric()) && k != "Title" && k != "Subject" {
            doc.pair(Name(k.as_bytes()), TextStr(&clean(v)));
        }
    }
    doc.finish();
    Ok(pdf.finish())
}

/// Hands out object numbers.
struct Ids(i32);

impl Ids {
    fn next(&mut self) -> Ref {
        self.0 += 1;
        Ref::new(self.0)
    }
}

/// The canvas's images, in mark order.
fn images(canvas: &Canvas) -> impl Iterator<Item = &RgbImage> {
    canvas.marks.iter().filter_map(|m| match m {
        Mark::Image { image, .. } => Some(image),
        _ => None,
    })
}

/// The fonts the text uses, each with the glyphs it keeps (old id → new id), and the
/// character each kept glyph draws (for the ToUnicode map).
struct Fonts {
    used: Vec<(usize, GlyphRemapper)>,
    chars: BTreeMap<(usize, u16), char>,
}

impl Fonts {
    fn collect(canvas: &Canvas) -> Self {
        let mut by_font: BTreeMap<usize, GlyphRemapper> = BTreeMap::new();
        let mut chars = BTreeMap::new();
        for m in &canvas.marks {
            if let Mark::Text { text, px, .. } | Mark::VerticalText { text, px, .. } = m {
                for g in placed_glyphs(text, *px) {
                    by_font.entry(g.font).or_default().remap(g.id);
                    chars.entry((g.font, g.id)).or_insert(g.c);
                }
            }
        }
        Self {
            used: by_font.into_iter().collect(),
            chars,
        }
    }

    /// Each kept glyph of `font`: its new id and the character it draws.
    fn chars_of(&self, font: usize, remapper: &GlyphRemapper) -> Vec<(u16, char)> {
        self.chars
            .range((font, 0)..=(font, u16::MAX))
            .filter_map(|(&(_, old), &c)| Some((remapper.get(old)?, c)))
            .collect()
    }

    /// The resource index of a font and a glyph's new id in its subset.
    fn lookup(&self, font: usize, id: u16) -> (usize, u16) {
        let k = self
            .used
            .iter()
            .position(|(f, _)| *f == font)
            .expect("every font used was collected");
        (
            k,
            self.used[k]
                .1
                .get(id)
                .expect("every glyph used was collected"),
        )
    }
}

/// Writes one font as a Type 0 font over a CID-keyed TrueType subset.
fn write_font(
    pdf: &mut Pdf,
    ids: &mut Ids,
    type0: Ref,
    (font, remapper): (usize, &GlyphRemapper),
    chars: &[(u16, char)],
) -> io::Result<()> {
    let (cid, descriptor, file, cmap) = (ids.next(), ids.next(), ids.next(), ids.next());
    let (name, data) = FONT_FILES[font];
    let subset = subsetter::subset(data, 0, remapper)
        .map_err(|e| io::Error::other(format!("subsetting {name}: {e:?}")))?;
    // A subset's name carries a six-letter tag (PDF 32000-1, 9.6.4).
    let tag = subset_tag(remapper);
    let base = format!("{tag}+{name}");
    let (em, ascent_u, descent_u, bbox) = font_metrics(font);
    let to_1000 = |v: f32| v * 1000.0 / em;
    let system = SystemInfo {
        registry: Str(b"Adobe"),
        ordering: Str(b"Identity"),
        supplement: 0,
    };

    pdf.type0_font(type0)
        .base_font(Name(base.as_bytes()))
        .encoding_predefined(Name(b"Identity-H"))
        .descendant_font(cid)
        .to_unicode(cmap);

    let widths: Vec<f32> = remapper
        .remapped_gids()
        .map(|old| to_1000(advance_units(font, old)))
        .collect();
    let mut cid_font = pdf.cid_font(cid);
    cid_font
        .subtype(CidFontType::Type2)
        .base_font(Name(base.as_bytes()))
        .system_info(system)
        .font_descriptor(descriptor)
        .cid_to_gid_map_predefined(Name(b"Identity"));
    cid_font.widths().consecutive(0, widths);
    cid_font.finish();

    let flags = if font == 1 {
        FontFlags::FIXED_PITCH | FontFlags::NON_SYMBOLIC
    } else {
        FontFlags::NON_SYMBOLIC
    };
    pdf.font_descriptor(descriptor)
        .name(Name(base.as_bytes()))
        .flags(flags)
        .bbox(Rect::new(
            to_1000(bbox[0]),
            to_1000(bbox[1]),
            to_1000(bbox[2]),
            to_1000(bbox[3]),
        ))
        .italic_angle(0.0)
        .ascent(to_1000(ascent_u))
        .descent(to_1000(descent_u))
        .cap_height(to_1000(ascent_u * 0.7))
        .stem_v(80.0)
        .font_file2(file);

    let compressed = zlib(&subset);
    pdf.stream(file, &compressed)
        .filter(Filter::FlateDecode)
        .pair(Name(b"Length1"), subset.len() as i32);

    let mut unicode = UnicodeCmap::new(Name(b"Custom"), system);
    for &(k, c) in chars {
        unicode.pair(k, c);
    }
    let cmap_data = unicode.finish();
    pdf.cmap(cmap, &cmap_data);
    Ok(())
}

/// A subset tag: six capital letters derived from the glyphs kept, so that two different
/// subsets of one font never share a name.
fn subset_tag(remapper: &GlyphRemapper) -> String {
    let mut hash: u32 = 2_166_136_261;
    for g in remapper.remapped_gids() {
        for b in g.to_le_bytes() {
            hash = (hash ^ u32::from(b)).wrapping_mul(16_777_619);
        }
    }
    (0..6)
        .map(|k| char::from(b'A' + ((hash >> (k * 5)) % 26) as u8))
        .collect()
}

/// The page's content: the background, then each mark in order.
fn draw(canvas: &Canvas, fonts: &Fonts) -> Content {
    let h = canvas.height as f32;
    let mut c = Content::new();
    c.transform([PT, 0.0, 0.0, PT, 0.0, 0.0]);
    fill(&mut c, canvas.background);
    c.rect(0.0, 0.0, canvas.width as f32, h).fill_nonzero();
    let mut image_k = 0;
    for mark in &canvas.marks {
        match mark {
            Mark::Fill {
                x,
                y,
                w,
                h: mh,
                color,
            } => {
                fill(&mut c, *color);
                let (w, mh) = (*w as f32, *mh as f32);
                c.rect(*x as f32, h - *y as f32 - mh, w, mh).fill_nonzero();
            }
            Mark::Text {
                text,
                at,
                px,
                align,
                color,
            } => {
                let (x, baseline) = text_origin(text, *at, *px, *align);
                fill(&mut c, *color);
                let at = |gx: f32| [1.0, 0.0, 0.0, 1.0, x + gx, h - baseline];
                show(&mut c, fonts, text, *px, at);
            }
            Mark::VerticalText {
                text,
                at,
                px,
                color,
            } => {
                // Turned 90° counter-clockwise about the centre of its box, as the raster.
                let right = ascent(*px) - line_height(*px) / 2.0;
                let start = at.1 + text_width(text, *px) / 2.0;
                fill(&mut c, *color);
                let at = |gx: f32| [0.0, 1.0, -1.0, 0.0, at.0 + right, h - start + gx];
                show(&mut c, fonts, text, *px, at);
            }
            Mark::Image { x, y, image } => {
                let (w, ih) = (image.width() as f32, image.height() as f32);
                c.save_state();
                c.transform([w, 0.0, 0.0, ih, *x as f32, h - *y as f32 - ih]);
                c.x_object(Name(format!("Im{image_k}").as_bytes()));
                c.restore_state();
                image_k += 1;
            }
        }
    }
    c
}

fn fill(c: &mut Content, [r, g, b]: [u8; 3]) {
    let f = |v: u8| f32::from(v) / 255.0;
    c.set_fill_rgb(f(r), f(g), f(b));
}

/// Shows a line of text run by run (a run is a stretch in one font), each run placed by the
/// text matrix `at(x)` of its first glyph's pen position, with the raster's kerning carried as
/// adjustments, so the glyphs land where the PNG has them.
fn show(c: &mut Content, fonts: &Fonts, text: &str, px: f32, at: impl Fn(f32) -> [f32; 6]) {
    let glyphs = placed_glyphs(text, px);
    let mut k = 0;
    while k < glyphs.len() {
        let font = glyphs[k].font;
        let end = glyphs[k..]
            .iter()
            .position(|g| g.font != font)
            .map_or(glyphs.len(), |n| k + n);
        let run = &glyphs[k..end];
        let (resource, _) = fonts.lookup(font, run[0].id);
        // The raster's `px` is the font's ascent-to-descent height; PDF sizes the em.
        let em = em_px(font, px);
        c.begin_text();
        c.set_font(Name(format!("F{resource}").as_bytes()), em);
        c.set_text_matrix(at(run[0].x));
        let mut shown = c.show_positioned();
        let mut items = shown.items();
        let mut pen = run[0].x;
        for g in run {
            let gap = g.x - pen;
            if gap.abs() > 1e-3 {
                // TJ moves left by a positive amount, in thousandths of the font size.
                items.adjust(-gap / em * 1000.0);
            }
            let (_, new) = fonts.lookup(font, g.id);
            items.show(Str(&new.to_be_bytes()));
            pen = g.x + g.advance;
        }
        items.finish();
        shown.finish();
        c.end_text();
        k = end;
    }
}

/// `data` as a zlib stream (what `/FlateDecode` reads).
fn zlib(data: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::new(6));
    z.write_all(data).expect("writing to memory");
    z.finish().expect("writing to memory")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::{HAlign, VAlign};

    #[test]
    fn a_pdf_holds_its_fonts_images_and_settings() {
        let (c, entries) = crate::canvas::test_canvas("x = ∠(Ns, Ng)", "y");
        let bytes = to_pdf(&c, "A figure", &entries).unwrap();
        assert!(bytes.starts_with(b"%PDF-"));
        let text = String::from_utf8_lossy(&bytes);
        assert!(text.contains("/Identity-H"), "CID fonts");
        assert!(text.contains("+Ubuntu-Light"), "the subset font");
        assert!(text.contains("/FontFile2"), "embedded");
        assert!(text.contains("/Subtype /Image"), "the image");
        assert!(text.contains("(A figure)"), "the title");
        assert!(
            text.contains("/Parameters (alpha=0.05 delta=0.1)"),
            "readable settings"
        );
        // 75 × 37.5 pt: 0.75 pt a pixel.
        assert!(text.contains("/MediaBox [0 0 75 37.5]"), "{text}");
    }

    #[test]
    fn every_glyph_used_maps_back_to_its_character() {
        let mut c = Canvas::new(100, 50, [255; 3]);
        let text = "y = ∠(Ns, ωi) − 0.5π";
        c.text(text, (0.0, 0.0), 12.0, (HAlign::Left, VAlign::Top), [0; 3]);
        let fonts = Fonts::collect(&c);
        let mut mapped = Vec::new();
        for (font, remapper) in &fonts.used {
            mapped.extend(fonts.chars_of(*font, remapper).into_iter().map(|(_, c)| c));
        }
        for ch in text.chars() {
            assert!(mapped.contains(&ch), "{ch}: {mapped:?}");
        }
    }
}
