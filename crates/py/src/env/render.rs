//! The renderings of `RobotEnv`: an RGB image (arena, path, robot, sensors) and a text
//! grid. The robot's outline and sensor positions come from `entrobot-sim`.

use entrobot_sim::{RobotWorld, body_corners};

/// An RGB image, row-major, 3 bytes a pixel.
pub(crate) struct Image {
    pub(crate) width: usize,
    pub(crate) height: usize,
    pub(crate) data: Vec<u8>,
}

/// Dark floor drawn around the white area (cm).
const MARGIN_CM: f64 = 8.0;

impl Image {
    fn put(&mut self, px: i64, py: i64, c: [u8; 3]) {
        if px >= 0 && py >= 0 && (px as usize) < self.width && (py as usize) < self.height {
            let i = (py as usize * self.width + px as usize) * 3;
            self.data[i..i + 3].copy_from_slice(&c);
        }
    }
}

pub(crate) fn render_rgb(world: &RobotWorld, path: &[(f64, f64)], scale: f64) -> Image {
    let p = world.params();
    let (aw, ah) = (p.arena_width, p.arena_height);
    let width = ((aw + 2.0 * MARGIN_CM) * scale).ceil() as usize;
    let height = ((ah + 2.0 * MARGIN_CM) * scale).ceil() as usize;
    let mut img = Image {
        width,
        height,
        data: vec![45; width * height * 3],
    };
    // World (cm) to pixel: y up in the world, down in the image.
    let to_px = |x: f64, y: f64| ((x + MARGIN_CM) * scale, (ah + MARGIN_CM - y) * scale);
    for row in 0..height {
        for col in 0..width {
            let x = (col as f64 + 0.5) / scale - MARGIN_CM;
            let y = ah + MARGIN_CM - (row as f64 + 0.5) / scale;
            if (0.0..=aw).contains(&x) && (0.0..=ah).contains(&y) {
                img.put(col as i64, row as i64, [255, 255, 255]);
            }
        }
    }
    let line = |img: &mut Image, a: (f64, f64), b: (f64, f64), c: [u8; 3]| {
        let (ax, ay) = to_px(a.0, a.1);
        let (bx, by) = to_px(b.0, b.1);
        let n = ((bx - ax).abs().max((by - ay).abs()).ceil() as usize).max(1);
        for i in 0..=n {
            let f = i as f64 / n as f64;
            img.put((ax + f * (bx - ax)) as i64, (ay + f * (by - ay)) as i64, c);
        }
    };
    for w in path.windows(2) {
        line(&mut img, w[0], w[1], [60, 110, 220]);
    }
    // The robot: a filled square, its heading, its sensors (red on dark, green on white).
    let pose = world.pose();
    let (c, s) = (pose.heading.cos(), pose.heading.sin());
    let half = p.robot_width / 2.0;
    let corners = body_corners(p, pose).map(|(wx, wy)| to_px(wx, wy));
    let (min_x, max_x) = corners
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.0), b.max(q.0)));
    let (min_y, max_y) = corners
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.1), b.max(q.1)));
    for py in (min_y.floor() as i64)..=(max_y.ceil() as i64) {
        for px in (min_x.floor() as i64)..=(max_x.ceil() as i64) {
            let (fx, fy) = (px as f64 + 0.5, py as f64 + 0.5);
            let mut sign = 0i32;
            let inside = (0..4).all(|k| {
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                let cross = (b.0 - a.0) * (fy - a.1) - (b.1 - a.1) * (fx - a.0);
                let sg = if cross >= 0.0 { 1 } else { -1 };
                if sign == 0 {
                    sign = sg;
                }
                sg == sign
            });
            if inside {
                img.put(px, py, [240, 160, 40]);
            }
        }
    }
    line(
        &mut img,
        (pose.x, pose.y),
        (pose.x + half * c, pose.y + half * s),
        [20, 20, 20],
    );
    let state = world.sensor_state().bits();
    let radius = (0.9 * scale).max(1.5);
    for (k, &(sx, sy)) in world.sensor_positions().iter().enumerate() {
        let colour = if state & (1 << k) != 0 {
            [220, 30, 30]
        } else {
            [30, 170, 60]
        };
        let (cx, cy) = to_px(sx, sy);
        let r = radius.ceil() as i64;
        for dy in -r..=r {
            for dx in -r..=r {
                if ((dx * dx + dy * dy) as f64) <= radius * radius {
                    img.put(cx as i64 + dx, cy as i64 + dy, colour);
                }
            }
        }
    }
    img
}

pub(crate) fn render_ansi(world: &RobotWorld, path: &[(f64, f64)], t: u64) -> String {
    let p = world.params();
    let (cols, rows) = (40usize, 24usize);
    let cell = |x: f64, y: f64| {
        let c = ((x / p.arena_width) * cols as f64)
            .floor()
            .clamp(0.0, cols as f64 - 1.0) as usize;
        let r = ((1.0 - y / p.arena_height) * rows as f64)
            .floor()
            .clamp(0.0, rows as f64 - 1.0) as usize;
        (r, c)
    };
    let mut grid = vec![vec![' '; cols]; rows];
    for &(x, y) in path {
        let (r, c) = cell(x, y);
        grid[r][c] = '.';
    }
    let pose = world.pose();
    let arrows = ['>', '^', '<', 'v'];
    let q = ((pose.heading / std::f64::consts::FRAC_PI_2).round() as usize) % 4;
    let (r, c) = cell(pose.x, pose.y);
    grid[r][c] = arrows[q];
    let mut s = String::new();
    s.push_str(&format!("+{}+\n", "-".repeat(cols)));
    for row in grid {
        s.push('|');
        s.extend(row);
        s.push_str("|\n");
    }
    s.push_str(&format!("+{}+\n", "-".repeat(cols)));
    s.push_str(&format!(
        "t={t} x={:.2} y={:.2} heading={:.3} state={}\n",
        pose.x,
        pose.y,
        pose.heading,
        world.sensor_state().name()
    ));
    s
}
