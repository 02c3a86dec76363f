//! rotlab's toolbox, shared by every lesson: number fields, number formatting, matrices, tables,
//! charts, colours, text pieces and the 3D figure. The names are flat (`widgets::NumberField`,
//! `widgets::fmt`); the files are one per kind of widget.

mod ball_pad;
mod below_the_fold;
mod chart;
mod color;
mod direction_handle;
mod field;
mod figure;
mod format;
mod keys;
mod live;
mod matrix;
mod plot2d;
mod table;
mod text;

pub use ball_pad::BallPad;
pub use below_the_fold::below_the_fold;
pub use chart::{bar_chart, line_chart, Bar, ChartAxes, Series};
pub use color::{
    axis_color, axis_colors, color32, palette, readable, readable_on, rgba, visible_on,
};
pub use direction_handle::DirectionHandle;
pub use field::{
    coordinate, order_picker, quat_fields, vec3_fields, AngleField, Edit, NumberField,
    MAX_MAGNITUDE, NOT_A_NUMBER,
};
pub use figure::{
    describe, figure_and_controls, fixed_figure_and_controls, scene_point, set_gpu_available,
    Figure,
};
pub use format::{
    fmt, fmt_basis, fmt_dec, fmt_fixed, fmt_point, fmt_quat, fmt_quat_with, fmt_sci, fmt_tip,
    fmt_vec,
};
pub use live::{live_label, live_region};
pub use matrix::{matrix, matrix2, matrix3};
pub use plot2d::{letter_f, letter_f_mapped, Plot2d};
pub use table::TextTable;
pub use text::{
    badge, conventions, conventions_link, erratum, erratum_from_sources, field_message, heading,
    inline_error, kv_rows, math, math_sized, note, section, section_title, with_mono_size,
};
