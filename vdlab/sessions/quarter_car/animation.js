// Session 2's animation (animation.py beside this file): "update the artists" for frame k,
// with the drawing's sizes in g. The player (vdlab/animate.js) is written into the page
// with this script inside its own function, where VDLAB_DRAW is its table of draw
// functions by kind; see the player for the arguments (lib.zigzag: a zig-zag spring).
VDLAB_DRAW.quarter_car = function (part, D, k, g, reduced, lib) {
  part("road").setAttribute("transform", "translate(" + D.shift[k] + ",0)");
  part("body").setAttribute("y", D.body[k] - g.body_height);
  const low = D.wheel ? D.wheel[k] - g.wheel_half : D.ground[k];
  part("spring").setAttribute("points", lib.zigzag(g.spring_x, D.body[k], low, g.spring_width));
  part("rod").setAttribute("y1", D.body[k]);
  part("rod").setAttribute("y2", (D.body[k] + low) / 2);
  part("pot").setAttribute("y", (D.body[k] + low) / 2 - 6);
  if (D.wheel) {
    part("wheel").setAttribute("y", D.wheel[k] - g.wheel_half);
    part("tyre").setAttribute("points",
      lib.zigzag(g.tyre_x, D.wheel[k] + g.wheel_half, D.ground[k], g.tyre_width));
  }
};
