//! The worksheet in the browser: its blocks as HTML in `<div id="print">` (hidden on screen;
//! on paper the only thing printed: web/style.css), then the browser's print dialog, which
//! prints it or saves it as a PDF. Only DOM text is written, never markup.

use web_sys::{Document, Element};

use super::{Block, Style, Worksheet};

/// Puts the app's worksheet of `lesson` in the page and opens the print dialog.
pub fn print(lesson: &str) -> Result<(), String> {
    let sheet = Worksheet::of_the_app(lesson)?;
    let window = web_sys::window().ok_or("no window")?;
    let document = window.document().ok_or("no document")?;
    let root = document
        .get_element_by_id("print")
        .ok_or("the page has no #print")?;
    root.set_text_content(None);
    for block in sheet.blocks() {
        root.append_child(&element(&document, &block)?.into())
            .map_err(|_| "the worksheet could not be put in the page")?;
    }
    // The title names the PDF a browser saves; print() returns once the dialog is closed.
    let page_title = document.title();
    document.set_title(&sheet.title());
    let printed = window.print();
    document.set_title(&page_title);
    printed.map_err(|_| "the browser would not print".to_owned())
}

/// One block as an element.
fn element(document: &Document, block: &Block) -> Result<Element, String> {
    let make = |tag: &str, class: &str| -> Result<Element, String> {
        let el = document
            .create_element(tag)
            .map_err(|_| format!("no <{tag}>"))?;
        if !class.is_empty() {
            el.set_class_name(class);
        }
        Ok(el)
    };
    let indented = |indent: &u8| format!("indent-{indent}");
    let append = |parent: &Element, child: &Element| {
        parent
            .append_child(child)
            .map(|_| ())
            .map_err(|_| "an element could not be added".to_owned())
    };
    Ok(match block {
        Block::Text {
            text,
            style,
            indent,
        } => {
            let (tag, class) = match style {
                Style::Title => ("h1", ""),
                Style::Heading => ("h2", ""),
                Style::Body => ("p", ""),
                Style::Note => ("p", "note"),
                Style::Math => ("p", "math"),
                Style::Small => ("p", "small"),
            };
            let el = make(tag, &format!("{class} {}", indented(indent)))?;
            el.set_text_content(Some(text));
            el
        }
        Block::Matrix { cells, indent } => {
            let table = make("table", &format!("matrix {}", indented(indent)))?;
            for row in cells {
                let tr = make("tr", "")?;
                for cell in row {
                    let td = make("td", "")?;
                    td.set_text_content(Some(cell));
                    append(&tr, &td)?;
                }
                append(&table, &tr)?;
            }
            table
        }
        Block::AnswerLine { label, indent } => {
            let p = make("p", &format!("answer {}", indented(indent)))?;
            p.set_text_content(Some(label));
            append(&p, &make("span", "line")?)?;
            p
        }
        Block::Rule => make("hr", "")?,
        Block::Space(points) => {
            // Through the CSSOM, which the page's CSP allows (a style attribute it would not).
            let div = make("div", "space")?;
            if let Some(div) = wasm_bindgen::JsCast::dyn_ref::<web_sys::HtmlElement>(&div) {
                let _ = div.style().set_property("height", &format!("{points}pt"));
            }
            div
        }
        Block::NewPage => make("div", "new-page")?,
        Block::Together(blocks) => {
            let div = make("div", "together")?;
            for b in blocks {
                append(&div, &element(document, b)?)?;
            }
            div
        }
    })
}
