#include "sim/MujocoModel.h"

#include <array>
#include <cstring>

namespace zmp::sim {

namespace {

struct VfsDeleter {
    void operator()(mjVFS* vfs) const {
        mj_deleteVFS(vfs);
        delete vfs;
    }
};

} // namespace

ModelPtr loadMjcf(std::string_view xml) {
    // MuJoCo 2.2 reads XML from a file name; its virtual file system gives it one in memory.
    // mjVFS holds 2000 file names of 1000 bytes: it lives on the heap.
    std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
    mj_defaultVFS(vfs.get());
    const char* name = "robot.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
        throw SimError("MuJoCo: cannot make the in-memory model file");
    }
    const int file = mj_findFileVFS(vfs.get(), name);
    std::memcpy(vfs->filedata[file], xml.data(), xml.size());
    std::array<char, 1024> error{};
    ModelPtr model(mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size())));
    if (!model) {
        throw SimError(std::string("MuJoCo refused the model: ") + error.data());
    }
    return model;
}

int objectId(const mjModel& model, mjtObj type, const std::string& name) {
    const int id = mj_name2id(&model, type, name.c_str());
    if (id < 0) {
        throw SimError("the MuJoCo model has no " + std::string(mju_type2Str(type)) + " '" + name +
                       "'");
    }
    return id;
}

} // namespace zmp::sim
