// Session 2's animation (animation.py beside this file): "update the artists" for frame k,
// with the drawing's sizes in g. The player (vdlab/animate.js) is written into the page
// with this script inside its own function, where VDLAB_DRAW is its table of draw
// functions by kind; see the player for the arguments (lib.zigzag: a zig-zag spring).
// SVG rows grow downwards: D.body is the body's bottom edge, D.wheel the wheel's centre,
// D.ground the road under the tyre; Python placed them so the springs never close up.
VDLAB_DRAW.quarter_car = function (part, D, k, g, reduced, lib) {
  part("road").setAttribute("transform", "translate(" + D.shift[k] + ",0)");
  const top = D.body[k];
  part("body").setAttribute("y", top - g.body_height);
  // the suspension stands on the wheel's top (two masses) or on the road (one mass)
  const low = D.wheel ? D.wheel[k] - g.wheel_half : D.ground[k];
  part("spring").setAttribute("points", lib.zigzag(g.spring_x, top, low, g.spring_width));
  // the damper: its cylinder stands on the same support, its rod hangs from the body into it
  part("pot").setAttribute("y", low - g.pot_height);
  part("rod").setAttribute("y1", top);
  part("rod").setAttribute("y2", low - g.pot_height / 2);
  if (!D.wheel) {
    part("plate").setAttribute("y1", low);
    part("plate").setAttribute("y2", low);
  } else {
    part("wheel").setAttribute("y", D.wheel[k] - g.wheel_half);
    part("tyre").setAttribute("points",
      lib.zigzag(g.tyre_x, D.wheel[k] + g.wheel_half, D.ground[k], g.tyre_width));
  }
};
