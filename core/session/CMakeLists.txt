# core/session: recording sessions in SQLite, reading them back, CSV export, the paper's
# performance indexes (eqs. 12-13), α_e and H_e of recorded walks (eqs. 9-10) and what they
# mean for the pending parameters. Qt Core (threads, timers) and Debian's sqlite3 C API; never
# Widgets. PerformanceIndexes is plain C++ so that the live loop can use it as it is.
zmp_add_library(zmp_session
  SOURCES
    LoopSample.h SessionEvent.h SessionMetadata.h SessionError.h StoredValue.h
    PerformanceIndexes.cpp PerformanceIndexes.h
    PercentEncoding.cpp PercentEncoding.h
    SqliteDatabase.cpp SqliteDatabase.h
    SessionSchema.cpp SessionSchema.h
    SessionCopy.cpp SessionCopy.h
    SessionAnnotator.cpp SessionAnnotator.h
    RecordingSummary.cpp RecordingSummary.h
    RecordingTally.cpp RecordingTally.h
    SessionCatalog.cpp SessionCatalog.h
    SessionTrash.cpp SessionTrash.h
    SessionFolderState.cpp SessionFolderState.h
    ParameterSetRecord.h SessionMarker.h
    InsertSql.cpp InsertSql.h
    SampleInserter.cpp SampleInserter.h
    SessionWriter.cpp SessionWriter.h
    SessionReader.cpp SessionReader.h
    CsvExport.cpp CsvExport.h
    ExportOutput.cpp ExportOutput.h
    SessionExportJob.cpp SessionExportJob.h
    SupportPhaseText.h
    SessionSwing.cpp SessionSwing.h
    SessionEstimate.cpp SessionEstimate.h
    SessionEstimates.cpp SessionEstimates.h
    EstimatedParameters.cpp EstimatedParameters.h
    ReplayClock.cpp ReplayClock.h
    ReplayCursor.cpp ReplayCursor.h
    SessionTimeline.cpp SessionTimeline.h
    ReplayPlayer.cpp ReplayPlayer.h
    TeacherSamples.cpp TeacherSamples.h
    SampleBlock.cpp SampleBlock.h
    RecordQueue.cpp RecordQueue.h
    RecorderStats.h
    RecorderWorker.cpp RecorderWorker.h
    Recorder.cpp Recorder.h
  PUBLIC_LIBS Qt6::Core zmp_estimation zmp_loop zmp_control
  PRIVATE_LIBS SQLite::SQLite3 zmp_version)
