// The player of vdlab's animations (vdlab/animate.py): play/pause, a time scrub, a time
// readout and a real-time clock. It is a classic script, written into the page right
// after the animation's HTML: it finds its animation as its own parent element, reads
// the frames from the <script type="application/json"> beside it, and moves the SVG's
// parts (data-part="...") with the draw function named by the data's "kind", which the
// animation's session brings (its animation.js, written in below).
// Several animations in one page each bring this script: everything is inside one
// function call, so nothing is declared twice.
(function () {
  "use strict";
  // "-0.00" reads "0.00"
  function vdlabFormat(v, digits) {
    return (Math.abs(v) < 0.5 * Math.pow(10, -digits) ? 0 : v).toFixed(digits);
  }

  // A zig-zag spring at x from height a down to height b (SVG pixels).
  function vdlabZigzag(x, a, b, width) {
    const n = 10, pts = [[x, a]];
    for (let i = 1; i < n; i++) {
      pts.push([x + (i % 2 ? -width / 2 : width / 2), a + (b - a) * (i - 0.5) / (n - 1)]);
    }
    pts.push([x, b]);
    return pts.map((p) => p.join(",")).join(" ");
  }

  // "Update the artists" for frame k, one function per animation kind: each session's
  // animation.js (vdlab/sessions/<name>/animation.js) registers its own in VDLAB_DRAW as
  // VDLAB_DRAW.<kind> = function (part, D, k, g, reduced, lib) {...}. vdlab/animate.py
  // writes the animation's one draw script in place of the marker line below, so it runs
  // inside this function too: nothing of it is declared in the page. `part(name)` is the
  // SVG element with data-part=name, `D` the frames' data, `g` the geometry given by
  // Python, `reduced` whether motion is to be reduced, and `lib` the helpers above.
  const VDLAB_DRAW = {};
  const VDLAB_LIB = { format: vdlabFormat, zigzag: vdlabZigzag };
  /* vdlab: the draw script */

  const root = document.currentScript.parentElement;
  const config = JSON.parse(root.querySelector("script.vdlab-anim-data").textContent);
  const D = config.data, N = D.t.length, FPS = config.fps, drawArtists = VDLAB_DRAW[config.kind];
  const part = (name) => root.querySelector('[data-part="' + name + '"]');
  const play = part("play"), scrub = part("scrub"), status = part("status");
  const reduced = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  function draw(k) {
    drawArtists(part, D, k, config.geometry, reduced, VDLAB_LIB);
    const time = "t = " + vdlabFormat(D.t[k], 2) + " s";
    part("time").textContent = time;
    scrub.value = k;
    scrub.setAttribute("aria-valuetext", time);
  }
  // The button says what it will do; a screen reader hears where the animation stopped
  // (the readout itself changes 25 times a second, so it is not announced).
  function button(playingNow) {
    play.querySelector("[aria-hidden]").textContent = playingNow ? "\u275A\u275A" : "\u25B6";
    play.querySelector(".vdlab-anim-word").textContent = playingNow ? "pause" : "play";
  }
  // The clock starts at the first requestAnimationFrame's own timestamp: the frame
  // times are all on that clock (a performance.now() taken at the click can be later
  // than the first frame's stamp, which gave frame -1), and k stays within 0..N-1.
  let playing = false, start = null, k0 = 0, raf = null;
  function stop() {
    if (!playing) return;
    playing = false; cancelAnimationFrame(raf); button(false);
    status.textContent = (+scrub.value >= N - 1 ? "Finished at " : "Paused at ")
      + part("time").textContent;
  }
  function tick(now) {
    if (start === null) start = now;
    const k = k0 + Math.max(0, Math.floor((now - start) / 1000 * FPS));
    if (k >= N - 1) { draw(N - 1); stop(); return; }
    draw(k); raf = requestAnimationFrame(tick);
  }
  play.onclick = function () {
    if (playing) { stop(); return; }
    k0 = (+scrub.value >= N - 1) ? 0 : +scrub.value;
    start = null; playing = true;
    button(true); status.textContent = "";
    raf = requestAnimationFrame(tick);
  };
  scrub.oninput = function () { stop(); draw(+scrub.value); };
  // Keyboard: Space plays and pauses, the arrow keys step one frame (the scrub does so
  // itself, as a range input; the button passes them on here).
  root.addEventListener("keydown", function (event) {
    if (event.key === " " && event.target !== play) {
      event.preventDefault(); play.click();
    } else if ((event.key === "ArrowRight" || event.key === "ArrowLeft") && event.target !== scrub) {
      event.preventDefault(); stop();
      const k = Math.min(N - 1, Math.max(0, +scrub.value + (event.key === "ArrowRight" ? 1 : -1)));
      draw(k);
    }
  });
  draw(0);
})();
