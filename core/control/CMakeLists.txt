# core/control: the balance controllers (none, PD, SVR, CoM state), the output stage (saturation, rate
# limit, torso/ankle split, joint limits), libsvm model and scaling files, and the trainer.
# Plain C++20 with Eigen and libsvm: no Qt.
zmp_add_library(zmp_control
  SOURCES
    Controller.h
    ComStateController.cpp ComStateController.h
    ControlSamples.cpp ControlSamples.h
    Errors.h
    FeatureScaling.cpp FeatureScaling.h
    OutputStage.cpp OutputStage.h
    PdController.cpp PdController.h
    Sha256.cpp Sha256.h
    SimdKernels.cpp SimdKernels.h
    Sidecar.cpp Sidecar.h
    SvrController.cpp SvrController.h
    SvrFeatures.cpp SvrFeatures.h
    SvrFiles.cpp SvrFiles.h
    SvrModel.cpp SvrModel.h
    SvrModelReader.cpp SvrModelReader.h
    SvrModelWriter.cpp SvrModelWriter.h
    SvrGridSearch.cpp SvrGridSearch.h
    SvrTrainer.cpp SvrTrainer.h
    LibsvmProblem.cpp LibsvmProblem.h
    TextFile.cpp TextFile.h
    TextInput.cpp TextInput.h
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS LibSVM::LibSVM)
