// Session 1's animation (animation.py beside this file): "update the artists" for frame k.
// The player (vdlab/animate.js) is written into the page with this script inside its own
// function, where VDLAB_DRAW is its table of draw functions by kind; see the player for
// the arguments (lib.format: "-0.00" reads "0.00").
VDLAB_DRAW.pendulum = function (part, D, k, g, reduced, lib) {
  part("rod").setAttribute("x2", D.px[k]); part("rod").setAttribute("y2", D.py[k]);
  part("bob").setAttribute("cx", D.px[k]); part("bob").setAttribute("cy", D.py[k]);
  const pts = [];  // the last two seconds of the path (none if motion is to be reduced)
  for (let j = reduced ? k : Math.max(0, k - g.trail); j <= k; j++) {
    pts.push(D.px[j] + "," + D.py[j]);
  }
  part("trail").setAttribute("points", pts.join(" "));
  part("label").textContent = "\u03B8 = " + lib.format(D.th[k], 1) + "\u00B0   d\u03B8/dt = "
    + lib.format(D.om[k], 0) + "\u00B0/s";
};
