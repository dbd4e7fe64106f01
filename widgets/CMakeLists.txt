# widgets/: reusable Qt widgets of the console. Knows core's types, never app/.
zmp_add_library(zmp_widgets
  SOURCES
    AboutDialog.cpp AboutDialog.h
    AxisFit.cpp AxisFit.h
    Channel.cpp Channel.h
    ChannelSeries.cpp ChannelSeries.h
    ColorScheme.cpp ColorScheme.h
    DecimalText.cpp DecimalText.h
    DockScroll.cpp DockScroll.h
    EmergencyStopKeys.cpp EmergencyStopKeys.h
    EstimateDialog.cpp EstimateDialog.h
    ExperimentDialog.cpp ExperimentDialog.h
    ExperimentWindow.cpp ExperimentWindow.h
    EventLog.cpp EventLog.h
    FileChooser.cpp FileChooser.h
    GaitSelector.cpp GaitSelector.h
    HLawEditor.cpp HLawEditor.h
    LinkStatusPanel.cpp LinkStatusPanel.h
    ConnectionPanel.cpp ConnectionPanel.h
    DisturbancePanel.cpp DisturbancePanel.h
    WalkControls.cpp WalkControls.h
    WalkSummary.cpp WalkSummary.h
    WindowFit.cpp WindowFit.h
    LivePlots.cpp LivePlots.h
    LivePlotsCurve.cpp LivePlotsCurve.h
    ControllerPanel.cpp ControllerPanel.h
    MetricsTable.cpp MetricsTable.h
    ParameterField.cpp ParameterField.h
    ParameterPanel.cpp ParameterPanel.h
    ReferencePreview.cpp ReferencePreview.h
    RerunDialog.cpp RerunDialog.h
    RunComparison.cpp RunComparison.h
    PlotCursor.cpp PlotCursor.h
    SampleHistory.cpp SampleHistory.h
    ReplayTimeline.cpp ReplayTimeline.h
    ReplayBar.cpp ReplayBar.h
    SupportShading.cpp SupportShading.h
    SvrTrainingRun.cpp SvrTrainingRun.h SvrTrainingCharts.cpp SvrTrainingCharts.h SvrTrainingDialog.cpp SvrTrainingDialog.h
    SessionAnalysisDialog.cpp SessionAnalysisDialog.h
    SessionEstimateText.cpp SessionEstimateText.h
    Notice.h
    SettingsStore.cpp SettingsStore.h
    SessionBrowser.cpp SessionBrowser.h
    SessionSortProxy.cpp SessionSortProxy.h
    SessionTableModel.cpp SessionTableModel.h
    UserGuideDialog.cpp UserGuideDialog.h
  PUBLIC_LIBS zmp_plot_files Qt6::Widgets Qt6::Svg Qt6::SerialPort Qwt::Qwt zmp_version zmp_loop zmp_balance zmp_link zmp_robot zmp_session)

# Plots drawn to files (PNG, SVG) without a window: the plots' export, the experiments' figures
# and the sweep's heat map; zmpctl experiment links this alone, not the console's widgets.
zmp_add_library(zmp_plot_files
  SOURCES
    PlotExport.cpp PlotExport.h
    ExperimentFiles.cpp ExperimentFiles.h
    FigurePlot.cpp FigurePlot.h
    SweepHeatMap.cpp SweepHeatMap.h
  PUBLIC_LIBS Qt6::Widgets Qt6::Svg Qwt::Qwt zmp_experiment)

# The console's icons, SVG so that they stay sharp at any scale (HiDPI); the application's own
# icon is resources/icons/zmp-console.svg, the one the package installs.
set_source_files_properties("${PROJECT_SOURCE_DIR}/resources/icons/zmp-console.svg"
  PROPERTIES QT_RESOURCE_ALIAS zmp-console.svg)
qt6_add_resources(zmp_widgets "zmp_icons" PREFIX "/icons" BASE icons
  FILES icons/stand.svg icons/walk.svg icons/stop.svg icons/resume.svg icons/emergency.svg
        icons/connect.svg icons/disconnect.svg
        "${PROJECT_SOURCE_DIR}/resources/icons/zmp-console.svg")
