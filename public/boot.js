// A classic script, not a module: browsers run it from file:// too, where they refuse the app's
// module scripts (and its stylesheet). Opened from disk, the page would wait for ever on
// "Loading ADL Studio…"; this says how to serve it instead. Allowed by the CSP as a file of the app.
(function () {
  if (location.protocol !== 'file:') return;
  var note = document.querySelector('.boot-note');
  if (!note) return;
  var code = function (text) {
    var c = document.createElement('code');
    c.textContent = text;
    return c;
  };
  note.className = 'fatal file-note';
  note.setAttribute('role', 'alert');
  note.replaceChildren(
    'ADL Studio must be served over http(s), not opened as a file: browsers do not run its code from file://. ',
    'In the project folder run ', code('npx vite preview'),
    ', or serve this folder with any static web server (for example ', code('python3 -m http.server'),
    ' run inside it), then open the address it prints.'
  );
})();
