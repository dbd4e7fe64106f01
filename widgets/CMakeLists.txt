# widgets/: reusable Qt widgets of the console. Knows core's types, never app/.
zmp_add_library(zmp_widgets
  SOURCES
    AboutDialog.cpp AboutDialog.h
    Channel.cpp Channel.h
    ChannelSeries.cpp ChannelSeries.h
    EventLog.cpp EventLog.h
    GaitSelector.cpp GaitSelector.h
    LinkStatusPanel.cpp LinkStatusPanel.h
    WalkControls.cpp WalkControls.h
    WalkSummary.cpp WalkSummary.h
    LivePlots.cpp LivePlots.h
    ParameterPanel.cpp ParameterPanel.h
    SampleHistory.cpp SampleHistory.h
    ReplayTimeline.cpp ReplayTimeline.h
    ReplayBar.cpp ReplayBar.h
  PUBLIC_LIBS Qt6::Widgets Qwt::Qwt zmp_version zmp_loop zmp_balance zmp_link zmp_robot zmp_session)
