// Starts the reveal.js deck of web/reveal-example.html (a file of its own: the pages run under
// a CSP without inline scripts). `hash: true` gives every slide its own link.
/* global Reveal */
Reveal.initialize({ hash: true, transition: 'slide', controls: true, progress: true, center: false, width: 1280, height: 800 });
