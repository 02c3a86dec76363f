//! The floors lessons are timed against: the app's shell with no lesson code, measured in the
//! same run on the same device (absolute times on this machine move by ±30%).

/// A frame with the app's shell and no lesson code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Floor {
    /// The top bar and the 230-point side panel, as the app lays them out, and one short label.
    Shell,
    /// The shell around a page of plain paragraphs of this many characters (`frames` takes the
    /// longest lesson's count).
    TextPage(usize),
}

impl Floor {
    /// Its name in the table.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Floor::Shell => "floor: shell",
            Floor::TextPage(_) => "floor: text page",
        }
    }

    pub fn show(&self, ui: &mut egui::Ui) {
        egui::Panel::top("floor-top").show(ui, |ui| {
            ui.label(egui::RichText::new("rotlab").strong().size(18.0));
        });
        egui::Panel::left("floor-side")
            .resizable(false)
            .exact_size(230.0)
            .show(ui, |ui| {
                ui.label("lessons");
            });
        egui::CentralPanel::default().show(ui, |ui| match self {
            Floor::Shell => {
                ui.label("A short label.");
            }
            Floor::TextPage(chars) => {
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        let sentence = "A rotation turns every vector about one axis through the \
                                        origin, keeping lengths and angles. ";
                        let mut left = *chars;
                        while left > 0 {
                            let n = left.min(480);
                            let paragraph: String = sentence.chars().cycle().take(n).collect();
                            ui.label(paragraph);
                            left -= n;
                        }
                    });
            }
        });
    }
}
