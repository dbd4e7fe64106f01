# core/loop: the balance loop in its worker thread, its state machine and its parameters.
zmp_add_library(zmp_loop
  SOURCES
    ActiveParameters.cpp ActiveParameters.h
    BalanceParameters.cpp BalanceParameters.h
    LoopStateMachine.cpp LoopStateMachine.h
    ParameterExchange.h
    ParameterPreset.cpp ParameterPreset.h
    PendingParameters.cpp PendingParameters.h
    ParameterSet.cpp ParameterSet.h ParameterSpec.h
    SampleRing.h
    Percentile.cpp Percentile.h
    LatencyWindow.cpp LatencyWindow.h
    LoopFigures.h
    WalkOutcome.cpp WalkOutcome.h
  PUBLIC_LIBS zmp_session_types Qt6::Core)

# The pipeline and the loop itself (they need every other part of core).
zmp_add_library(zmp_balance
  SOURCES
    BalanceLoop.cpp BalanceLoop.h
    LoopThread.cpp LoopThread.h
    RecorderSink.h
    BalancePipeline.cpp BalancePipeline.h
    ReferencePlan.cpp ReferencePlan.h
    GaitFile.cpp GaitFile.h
    WalkResult.cpp WalkResult.h
    WalkRun.cpp WalkRun.h
    WalkRecording.cpp WalkRecording.h
    WhatIfRun.cpp WhatIfRun.h
  PUBLIC_LIBS zmp_loop zmp_gait zmp_robot zmp_signal zmp_control zmp_link zmp_session zmp_system Qt6::Core)
