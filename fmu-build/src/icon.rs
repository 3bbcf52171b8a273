//! The icon every FMU carries.

/// `model.png`, the icon tools show on the FMU's block (FMI 2.0, 2.3): an
/// energy tank, partly filled, over a spring and a damper between two walls.
pub fn icon() -> Vec<u8> {
    const W: usize = 128;
    let mut px = vec![[255u8, 255, 255, 0]; W * W];
    let mut put = |x: i32, y: i32, c: [u8; 4]| {
        if (0..W as i32).contains(&x) && (0..W as i32).contains(&y) {
            px[y as usize * W + x as usize] = c;
        }
    };
    let (ink, water, paper) = ([40, 48, 64, 255], [52, 120, 220, 255], [250, 250, 252, 255]);
    // the card
    for y in 4..124 {
        for x in 4..124 {
            put(x, y, paper);
        }
    }
    // the tank: an outline, two thirds full
    for y in 12..64 {
        for x in 40..88 {
            if !(43..85).contains(&x) || y >= 61 {
                put(x, y, ink);
            } else if y >= 30 {
                put(x, y, water);
            }
        }
    }
    // two walls, a spring (zigzag) above and a damper (piston) below
    for y in 76..120 {
        for x in [12, 13, 14, 113, 114, 115] {
            put(x, y, ink);
        }
    }
    for x in 15..113 {
        let y = 84 + ((x - 15i32) % 12 - 6).abs() - 3;
        put(x, y, ink);
        put(x, y + 1, ink);
    }
    for x in (15..60).chain(89..113) {
        put(x, 108, ink);
        put(x, 109, ink);
    }
    for y in 100..118 {
        put(60, y, ink);
        put(61, y, ink);
    }
    for x in 56..90 {
        put(x, 99, ink);
        put(x, 118, ink);
    }
    for y in 99..119 {
        put(89, y, ink);
    }
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, W as u32, W as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().expect("a PNG header");
        w.write_image_data(&px.concat()).expect("the icon's pixels");
    }
    bytes
}
