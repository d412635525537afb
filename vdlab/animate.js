// The player of vdlab's animations (vdlab/animate.py): play/pause, a time scrub, a time
// readout and a real-time clock. It is a classic script, written into the page right
// after the animation's HTML: it finds its animation as its own parent element, reads
// the frames from the <script type="application/json"> beside it, and moves the SVG's
// parts (data-part="...") with the draw function named by the data's "kind".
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

  // "Update the artists" for frame k, one function per animation: `part(name)` is the SVG
  // element with data-part=name, `D` the frames' data, `g` the geometry given by Python.
  const VDLAB_DRAW = {
    pendulum(part, D, k, g, reduced) {
      part("rod").setAttribute("x2", D.px[k]); part("rod").setAttribute("y2", D.py[k]);
      part("bob").setAttribute("cx", D.px[k]); part("bob").setAttribute("cy", D.py[k]);
      const pts = [];  // the last two seconds of the path (none if motion is to be reduced)
      for (let j = reduced ? k : Math.max(0, k - g.trail); j <= k; j++) {
        pts.push(D.px[j] + "," + D.py[j]);
      }
      part("trail").setAttribute("points", pts.join(" "));
      part("label").textContent = "\u03B8 = " + vdlabFormat(D.th[k], 1) + "\u00B0   d\u03B8/dt = "
        + vdlabFormat(D.om[k], 0) + "\u00B0/s";
    },
    quarter_car(part, D, k, g) {
      part("road").setAttribute("transform", "translate(" + D.shift[k] + ",0)");
      part("body").setAttribute("y", D.body[k] - g.body_height);
      const low = D.wheel ? D.wheel[k] - g.wheel_half : D.ground[k];
      part("spring").setAttribute("points", vdlabZigzag(g.spring_x, D.body[k], low, g.spring_width));
      part("rod").setAttribute("y1", D.body[k]);
      part("rod").setAttribute("y2", (D.body[k] + low) / 2);
      part("pot").setAttribute("y", (D.body[k] + low) / 2 - 6);
      if (D.wheel) {
        part("wheel").setAttribute("y", D.wheel[k] - g.wheel_half);
        part("tyre").setAttribute("points",
          vdlabZigzag(g.tyre_x, D.wheel[k] + g.wheel_half, D.ground[k], g.tyre_width));
      }
    },
    wheel(part, D, k) {
      part("spokes").setAttribute("transform", "rotate(" + D.ang[k] + ")");
      part("ground").setAttribute("transform", "translate(" + D.shift[k] + ",0)");
      part("label").textContent = "Vx = " + vdlabFormat(D.vx[k], 2) + " m/s   \u03C9R = "
        + vdlabFormat(D.wr[k], 2) + " m/s";
    },
  };

  const root = document.currentScript.parentElement;
  const config = JSON.parse(root.querySelector("script.vdlab-anim-data").textContent);
  const D = config.data, N = D.t.length, FPS = config.fps, drawArtists = VDLAB_DRAW[config.kind];
  const part = (name) => root.querySelector('[data-part="' + name + '"]');
  const play = part("play"), scrub = part("scrub"), status = part("status");
  const reduced = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  function draw(k) {
    drawArtists(part, D, k, config.geometry, reduced);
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
