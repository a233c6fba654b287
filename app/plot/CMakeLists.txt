# The tip-trace plot widget, drawn with Dear ImGui's ImDrawList (no GL here: any ImGui
# renderer backend shows it — the viewer's window or the headless snapshot).
#   rfem_plot   nice_ticks (pure axis maths), trace_plot (the widget), tip_trace_panel (U2, U3, θ, U)
add_library(rfem_plot STATIC nice_ticks.cpp trace_plot.cpp tip_trace_panel.cpp)
target_include_directories(rfem_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rfem_plot PUBLIC PkgConfig::IMGUI PRIVATE rfem_warnings)
