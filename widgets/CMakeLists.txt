# widgets/: reusable Qt widgets of the console. Knows core's types, never app/.
zmp_add_library(zmp_widgets
  SOURCES
    AboutDialog.cpp AboutDialog.h
    AxisFit.cpp AxisFit.h
    Channel.cpp Channel.h
    ChannelSeries.cpp ChannelSeries.h
    EventLog.cpp EventLog.h
    GaitSelector.cpp GaitSelector.h
    LinkStatusPanel.cpp LinkStatusPanel.h
    WalkControls.cpp WalkControls.h
    WalkSummary.cpp WalkSummary.h
    LivePlots.cpp LivePlots.h
    MetricsTable.cpp MetricsTable.h
    ParameterPanel.cpp ParameterPanel.h
    PlotCursor.cpp PlotCursor.h
    PlotExport.cpp PlotExport.h
    SampleHistory.cpp SampleHistory.h
    SupportShading.cpp SupportShading.h
  PUBLIC_LIBS Qt6::Widgets Qt6::Svg Qwt::Qwt zmp_version zmp_loop zmp_balance zmp_link zmp_robot)
