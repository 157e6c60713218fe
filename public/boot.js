// A classic script, not a module: browsers run it from file:// too, where most refuse the app's
// module scripts (Chromium does; Firefox runs them). Opened from disk in such a browser, the page
// would wait for ever on "Loading ADL Studio…"; this says how to serve it instead. Module scripts
// run before the page's load event, and src/main.ts marks the page when it runs: no mark by then
// means it never will. Allowed by the CSP as a file of the app.
(function () {
  if (location.protocol !== 'file:') return;
  addEventListener('load', function () {
    var note = document.querySelector('.boot-note');
    if (document.documentElement.hasAttribute('data-app') || !note) return;
    var code = function (text) {
      var c = document.createElement('code');
      c.textContent = text;
      return c;
    };
    note.className = 'fatal file-note';
    note.setAttribute('role', 'alert');
    note.replaceChildren(
      'ADL Studio must be served over http(s), not opened as a file: this browser does not run its code from file://. ',
      'In the project folder run ', code('npx vite preview'),
      ', or serve this folder with any static web server (for example ', code('python3 -m http.server'),
      ' run inside it), then open the address it prints.'
    );
  });
})();
