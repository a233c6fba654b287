# The tip-trace plot widget, drawn with Dear ImGui's ImDrawList (no GL here: any ImGui
# renderer backend shows it — the viewer's window or the headless snapshot).
#   rfem_plot   nice_ticks, log_axis (pure axis maths), trace_plot (the widget), tip_trace_panel (U2, U3, θ, U),
#               work_precision_chart (the log-log charts of rfem bench)
add_library(rfem_plot STATIC nice_ticks.cpp log_axis.cpp trace_plot.cpp tip_trace_panel.cpp work_precision_chart.cpp sweep_chart.cpp
                           color_bar.cpp)
target_include_directories(rfem_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rfem_plot PUBLIC PkgConfig::IMGUI PRIVATE rfem_warnings)
