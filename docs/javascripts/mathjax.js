window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"]],
    displayMath: [["\\[", "\\]"]],
    processEscapes: true,
    processEnvironments: true
  },
  options: {
    // the menu's speech explorer would fetch its rule engine from a CDN: no menu
    enableMenu: false,
    ignoreHtmlClass: ".*|",
    processHtmlClass: "arithmatex"
  }
};
