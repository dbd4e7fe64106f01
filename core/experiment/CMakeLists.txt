# core/experiment: the paper's experiments on the twin (the simulated robot, lock-step) as one
# code path for zmpctl experiment and the console's Experiments menu: the walks of an
# experiment on a pool of workers, their cells, the table1/table2/sweep definitions, the paper's
# values (docs/results.md).
zmp_add_library(zmp_experiment
  SOURCES
    CancelToken.cpp CancelToken.h
    Experiment.cpp Experiment.h
    ExperimentError.h
    ExperimentLimits.cpp ExperimentLimits.h
    ExperimentReport.cpp ExperimentReport.h
    BackgroundExperiment.cpp BackgroundExperiment.h
    ExperimentSetup.h
    FigureRun.cpp FigureRun.h
    Figures.cpp Figures.h
    GridAxis.cpp GridAxis.h
    PaperValues.h
    Spread.cpp Spread.h
    Sweep.cpp Sweep.h
    Table1.cpp Table1.h
    Table2.cpp Table2.h
    TextTable.cpp TextTable.h
    TwinWalk.cpp TwinWalk.h
    WalkProgress.cpp WalkProgress.h
  PUBLIC_LIBS zmp_balance zmp_estimation zmp_session zmp_robot zmp_version Qt6::Core
  PRIVATE_LIBS zmp_sim_transport)
