# Reusable Qt widgets (canvas, editors, plot panels) come with the GUI issue; the core stays headless.
