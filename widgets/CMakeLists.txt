# Reusable Qt widgets of the workbench: canvases, plot panels, field forms and item models. They
# know the core's model types but no document, undo stack or run: the app wires them.
add_library(variplan_widgets STATIC
  CanvasView.h CanvasView.cpp
  ArmCanvas.h ArmCanvas.cpp
  TaskPointCanvas.h TaskPointCanvas.cpp
  PlanarPkmCanvas.h PlanarPkmCanvas.cpp
  FiveBarCanvas.h FiveBarCanvas.cpp
  GoughStewartCanvas.h GoughStewartCanvas.cpp
  PlotPanel.h PlotPanel.cpp
  LiveSeries.h LiveSeries.cpp
  FieldForm.h FieldForm.cpp
  LinkTableModel.h LinkTableModel.cpp
  PassageTableModel.h PassageTableModel.cpp
  PoseTableModel.h PoseTableModel.cpp
)
target_include_directories(variplan_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(variplan_widgets PUBLIC variplan_core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
  PRIVATE variplan_warnings)
