// Small layout helpers of the rpr3-gauss book (loaded on every page, see _config.yml).
//
// * A table, display equation or code block that is wider than its column
//   scrolls inside its own box; it gets the class `rpr3-scrolls`, which shows
//   a "scroll sideways" hint above it (book/_static/rpr3-book.css), so that a
//   reader on a phone knows there is more.
// * A table with the class `rpr3-stack` is laid out as one block per row on a
//   phone: each cell is labelled with its column's header (data-label).
(function () {
  "use strict";
  const WIDE = "main .pst-scrollable-table-container, main div.math, main mjx-container[display=\"true\"], main div.highlight";

  function stackLabels() {
    for (const table of document.querySelectorAll("main table.rpr3-stack")) {
      const heads = Array.from(table.querySelectorAll("thead th"), (th) => th.textContent.trim());
      for (const row of table.querySelectorAll("tbody tr")) {
        Array.from(row.children).forEach((cell, k) => { if (heads[k]) cell.setAttribute("data-label", heads[k]); });
      }
    }
  }

  function markScrolling() {
    for (const box of document.querySelectorAll(WIDE)) {
      const scrolls = box.scrollWidth > box.clientWidth + 1;
      box.classList.toggle("rpr3-scrolls", scrolls);
    }
  }

  let pending = false;
  const schedule = () => { if (!pending) { pending = true; requestAnimationFrame(() => { pending = false; markScrolling(); }); } };

  function start() {
    stackLabels();
    markScrolling();
    window.addEventListener("resize", schedule);
    // Display math is laid out by MathJax after load: check again when it is done.
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) mj.startup.promise.then(schedule);
    if (document.fonts && document.fonts.ready) document.fonts.ready.then(schedule);
    window.rpr3Layout = { markScrolling };
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
