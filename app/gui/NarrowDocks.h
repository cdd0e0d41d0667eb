#pragma once
// Editors that fit the width of their dock: a side dock is a fifth of the window (about 256 px at
// 1280 x 720), and the editors' labels and choices are sentences ("through passages (joint space:
// the end effector ...)"). Cut at the dock's edge they read as "Method (adaptive-gain: the paper's ste"
// behind a horizontal scroll bar; wrapped and elided they read whole, the full text in the combo's
// list and its tooltip.

class QWidget;

namespace variplan::gui {

/// Labels wrap, combo boxes ask for a few characters and elide the rest, form rows put a long
/// label above its field: everything under root, as it is now (call it again after adding rows).
void fitToNarrowDock(QWidget* root);

}  // namespace variplan::gui
