// Session 3's animation, the wheel (animation.py beside this file): "update the artists"
// for frame k: the spokes turn with the wheel, the ground marks slide with the car. The
// player (vdlab/animate.js) is written into the page with this script inside its own
// function, where VDLAB_DRAW is its table of draw functions by kind; see the player for
// the arguments (lib.format: "-0.00" reads "0.00").
VDLAB_DRAW.wheel = function (part, D, k, g, reduced, lib) {
  part("spokes").setAttribute("transform", "rotate(" + D.ang[k] + ")");
  part("ground").setAttribute("transform", "translate(" + D.shift[k] + ",0)");
  part("label").textContent = "Vx = " + lib.format(D.vx[k], 2) + " m/s   \u03C9R = "
    + lib.format(D.wr[k], 2) + " m/s";
};
