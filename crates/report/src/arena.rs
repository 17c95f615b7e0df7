//! Figures 2 and 3: the arena to scale with each policy's first evaluation run (the robot's
//! body and sensors drawn where the simulator puts them, [`entrobot_sim::Body`]), and the 16
//! sensor states.

use crate::chart::{
    Anchor, Axis, BLACK, BORDER, Drawn, INK, Rgb, SeriesInfo, SeriesKind, Svg, WHITE, num,
};
use crate::data::{Move, Results};
use entrobot_sim::{Body, Pose, SensorState};

const START: Rgb = Rgb(0x1e, 0x7a, 0x3a);
const END: Rgb = Rgb(0xb0, 0x24, 0x24);
const PATH: Rgb = Rgb(0x2b, 0x5c, 0xb8);
const GREY: Rgb = Rgb(0xb0, 0xb0, 0xb0);

/// Draws the robot of move `m` (its body, a line from its centre to its front, its sensors
/// filled where they read dark) with `to_px` mapping cm to pixels.
fn robot(
    svg: &mut Svg,
    m: &Move,
    body: &Body,
    color: Rgb,
    to_px: &dyn Fn((f64, f64)) -> (f64, f64),
) {
    let pose = Pose {
        x: m.x,
        y: m.y,
        heading: m.heading,
    };
    let outline: Vec<(f64, f64)> = body.corners_at(pose).iter().map(|&p| to_px(p)).collect();
    let stroke = format!(
        " stroke=\"{}\" stroke-width=\"2\" stroke-linejoin=\"round\"",
        color.hex()
    );
    svg.polygon(&outline, "none", &stroke);
    svg.line(
        to_px((m.x, m.y)),
        to_px(Body::to_world(pose, body.front())),
        color,
        2.0,
        " stroke-linecap=\"round\"",
    );
    for (i, p) in body.sensors_at(pose).iter().enumerate() {
        let dark = m.state & (1 << i) != 0;
        let fill = if dark { BLACK } else { WHITE };
        svg.circle(
            to_px(*p),
            3.0,
            &fill.hex(),
            " stroke=\"#000000\" stroke-width=\"1\"",
        );
    }
}

pub(crate) fn arena_figure(r: &Results) -> Drawn {
    let w = &r.manifest.config.world;
    let (aw, ah) = (w.arena_width, w.arena_height);
    let body = Body::of(w);
    let pad = 8.0f64; // cm of dark border drawn around the white area
    let scale = 230.0 / (aw + 2.0 * pad); // pixels per cm
    let (plot_w, plot_h) = ((aw + 2.0 * pad) * scale, (ah + 2.0 * pad) * scale);
    // Room around each plot: its title above, tick labels and the axis description left and
    // below, and a gap to the next panel; a margin around the whole figure.
    let (title_h, left, below, gap, margin) = (22.0, 46.0, 40.0, 18.0, 14.0);
    let panel_w = left + plot_w + gap;
    let panel_h = title_h + plot_h + below;
    let n = r.trajectories.len().max(1);
    let cols = n.min(3);
    let rows = n.div_ceil(cols);
    let legend_h = 30.0;
    let width = 2.0 * margin + panel_w * cols as f64 - gap;
    let height = 2.0 * margin + panel_h * rows as f64 + legend_h;
    let x_axis = Axis::nice(0.0, aw, true, 2);
    let y_axis = Axis::nice(0.0, ah, true, 2);

    let mut svg = Svg::new(width, height);
    let mut series = Vec::new();
    for (i, (policy, moves)) in r.trajectories.iter().enumerate() {
        let ox = margin + (i % cols) as f64 * panel_w + left;
        let oy = margin + (i / cols) as f64 * panel_h + title_h;
        let to_px = |(x, y): (f64, f64)| (ox + (x + pad) * scale, oy + (ah + pad - y) * scale);
        svg.text(
            (ox, oy - 8.0),
            13.0,
            Anchor::Start,
            INK,
            "",
            &format!("policy {policy}: first run, {} moves", moves.len()),
        );
        svg.rect(ox, oy, plot_w, plot_h, BORDER, "");
        let (wx, wy) = to_px((0.0, ah));
        svg.rect(wx, wy, aw * scale, ah * scale, WHITE, "");
        // Integer cm ticks on the white area's edges.
        let base = oy + plot_h;
        svg.line((ox, base), (ox + plot_w, base), INK, 1.0, "");
        svg.line((ox, oy), (ox, base), INK, 1.0, "");
        for &t in x_axis.ticks.iter().filter(|&&t| t <= aw) {
            let x = to_px((t, 0.0)).0;
            svg.line((x, base), (x, base + 4.0), INK, 1.0, "");
            svg.text(
                (x, base + 16.0),
                10.0,
                Anchor::Middle,
                INK,
                "",
                &x_axis.label(t),
            );
        }
        for &t in y_axis.ticks.iter().filter(|&&t| t <= ah) {
            let y = to_px((0.0, t)).1;
            svg.line((ox - 4.0, y), (ox, y), INK, 1.0, "");
            svg.text(
                (ox - 6.0, y + 3.5),
                10.0,
                Anchor::End,
                INK,
                "",
                &y_axis.label(t),
            );
        }
        svg.text(
            (ox + plot_w / 2.0, base + 31.0),
            11.0,
            Anchor::Middle,
            INK,
            "",
            "x (cm)",
        );
        let (dx, dy) = (ox - 34.0, oy + plot_h / 2.0);
        svg.text(
            (dx, dy),
            11.0,
            Anchor::Middle,
            INK,
            &format!(" transform=\"rotate(-90 {} {})\"", num(dx), num(dy)),
            "y (cm)",
        );
        let path: Vec<(f64, f64)> = moves.iter().map(|m| to_px((m.x, m.y))).collect();
        svg.polyline(&path, PATH, 1.0, " stroke-opacity=\"0.8\"");
        series.push(SeriesInfo {
            name: format!("policy {policy} path"),
            kind: SeriesKind::Path,
            color: PATH.hex(),
            points: moves.len(),
        });
        for (m, color) in [(moves.first(), START), (moves.last(), END)] {
            if let Some(m) = m {
                robot(&mut svg, m, &body, color, &to_px);
            }
        }
    }
    // The legend strip under the panels.
    let y = height - margin - legend_h / 2.0 + 4.0;
    let mut x = margin + left;
    svg.line((x, y - 4.0), (x + 26.0, y - 4.0), PATH, 2.0, "");
    svg.text(
        (x + 32.0, y),
        12.0,
        Anchor::Start,
        INK,
        "",
        "path of the robot's centre",
    );
    x += 210.0;
    for (c, label) in [(START, "start pose"), (END, "last recorded pose")] {
        let stroke = format!(" stroke=\"{}\" stroke-width=\"2\"", c.hex());
        svg.polygon(
            &[
                (x, y - 10.0),
                (x + 12.0, y - 10.0),
                (x + 12.0, y + 2.0),
                (x, y + 2.0),
            ],
            "none",
            &stroke,
        );
        svg.text((x + 18.0, y), 12.0, Anchor::Start, INK, "", label);
        x += if label == "start pose" { 100.0 } else { 150.0 };
    }
    for (fill, label) in [
        (BLACK, "sensor on dark floor"),
        (WHITE, "sensor on white floor"),
    ] {
        svg.circle(
            (x + 4.0, y - 4.0),
            4.0,
            &fill.hex(),
            " stroke=\"#000000\" stroke-width=\"1\"",
        );
        svg.text((x + 12.0, y), 12.0, Anchor::Start, INK, "", label);
        x += 160.0;
    }
    Drawn {
        title: "Figure 2: the arena and the robot's paths".into(),
        caption: format!(
            "The arena to scale: the white area is {aw} × {ah} cm, surrounded by the dark border. \
             Each panel is the first frozen evaluation run of one policy ({} moves from the \
             start pose): the path of the robot's centre, the start pose and the pose before the \
             last move drawn as the {} cm square body with a line towards its front and its four \
             corner sensors, filled where the sensor reads dark.",
            r.manifest.config.evaluation.moves, w.robot_width
        ),
        svg: svg.finish(),
        series,
    }
}

pub(crate) fn states_figure(r: &Results) -> Drawn {
    let counts = r.learning_state_counts();
    let total: u64 = counts.iter().sum();
    let (cell_w, cell_h, cols) = (190.0, 150.0, 4usize);
    let (title_h, margin) = (40.0, 10.0);
    let width = cell_w * cols as f64 + 2.0 * margin;
    let height = title_h + cell_h * 4.0 + 2.0 * margin;
    let mut svg = Svg::new(width, height);
    svg.text(
        (width / 2.0, margin + 18.0),
        15.0,
        Anchor::Middle,
        INK,
        " font-weight=\"bold\"",
        &format!("The 16 sensor states (front up) and how often each was met in the learning trial ({total} moves)"),
    );
    for s in SensorState::all() {
        let i = s.index();
        let (cx, cy) = (
            margin + (i % cols) as f64 * cell_w + cell_w / 2.0,
            margin + title_h + (i / cols) as f64 * cell_h + 48.0,
        );
        let seen = counts[i] > 0;
        let c = if seen { INK } else { GREY };
        let h = 30.0;
        let stroke = format!(" stroke=\"{}\" stroke-width=\"2\"", c.hex());
        svg.polygon(
            &[
                (cx - h, cy - h),
                (cx + h, cy - h),
                (cx + h, cy + h),
                (cx - h, cy + h),
            ],
            "none",
            &stroke,
        );
        // The front: a small arrow below the top edge.
        svg.polygon(
            &[
                (cx - 7.0, cy - h + 12.0),
                (cx + 7.0, cy - h + 12.0),
                (cx, cy - h + 3.0),
            ],
            &c.hex(),
            "",
        );
        // FL top-left, FR top-right, RL bottom-left, RR bottom-right.
        let corners = [
            (cx - h, cy - h),
            (cx + h, cy - h),
            (cx - h, cy + h),
            (cx + h, cy + h),
        ];
        for (b, p) in corners.iter().enumerate() {
            let dark = s.bits() & (1 << b) != 0;
            let fill = if dark { BLACK } else { WHITE };
            svg.circle(*p, 8.0, &fill.hex(), &stroke);
        }
        svg.text(
            (cx, cy + h + 26.0),
            13.0,
            Anchor::Middle,
            c,
            "",
            &format!("{} = {}", s.bits(), s.name()),
        );
        let n = counts[i];
        let text = if !seen {
            "never met".to_string()
        } else {
            format!("{n} ({:.1}%)", 100.0 * n as f64 / total.max(1) as f64)
        };
        svg.text((cx, cy + h + 44.0), 13.0, Anchor::Middle, c, "", &text);
    }
    let series = SensorState::all()
        .map(|s| SeriesInfo {
            name: s.name(),
            kind: SeriesKind::Markers,
            color: INK.hex(),
            points: counts[s.index()] as usize,
        })
        .collect();
    Drawn {
        title: "Figure 3: the robot's sensor states".into(),
        caption: format!(
            "The 16 sensor states, numbered by the bitmask FL = 1, FR = 2, RL = 4, RR = 8, each \
             drawn as the robot seen from above with its front up and its dark sensors filled, \
             with how many of the {total} decision points of the learning trial met it (grey: \
             never met)."
        ),
        svg: svg.finish(),
        series,
    }
}
