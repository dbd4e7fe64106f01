#pragma once

#include "link/Transport.h"
#include "sim/DisturbanceInbox.h"
#include "sim/Simulator.h"

#include <QTimer>

#include <memory>

namespace zmp::sim {

/// The built-in simulated robot as a link transport: the console's loop talks to it exactly as
/// to a serial port (the same codec, handshake, watchdog), in the loop's own thread.
///  - RealTime: one control period of physics every period of wall time (the GUI's default).
///  - LockStep: the next period is simulated as soon as the command answering the last sensor
///    frame arrives, so a walk runs as fast as the machine allows and the controller is never
///    late; while the console sends no commands (connected, holding) it falls back to real time.
///    The robot's clock starts at the console's HELLO (no period runs before it), so that a
///    console which stands the robot at a fixed period of the robot's (loop::WalkRun does)
///    walks the same walk to the bit whatever the machine's load (docs/reliability.md).
class SimTransport : public link::Transport {
    Q_OBJECT
public:
    enum class Pacing { RealTime, LockStep };

    SimTransport(const robot::RobotDescription& robot, const SimulatorConfig& config, Pacing pacing,
                 QObject* parent = nullptr);
    ~SimTransport() override;

    bool write(std::span<const std::uint8_t> bytes) override;
    QString describe() const override;

    /// Disturbances scheduled when the simulator starts (and again after each reopening).
    void setDisturbances(std::vector<Disturbance> disturbances) {
        disturbances_ = std::move(disturbances);
    }
    /// Where other threads post disturbances to apply at run time (applied at the start of the
    /// next period while open; dropped, not kept, while closed). May be null.
    void setInbox(std::shared_ptr<DisturbanceInbox> inbox) { inbox_ = std::move(inbox); }
    /// The running simulator; null while closed. Loop thread only.
    Simulator* simulator() { return simulator_.get(); }
    Pacing pacing() const { return pacing_; }

protected:
    Attempt attemptOpen(QString& error) override;
    void release() override;

private:
    void tick();
    void schedule();
    /// One period of the simulator, after the disturbances posted meanwhile.
    void runPeriod();

    /// Runs `f` with the simulator kept alive until it returns: the console may close the
    /// link from inside a frame the simulator delivers (the let-go after a walk), and the
    /// simulator must not be destroyed under its own call.
    template <typename F> void withSimulator(F&& f);

    robot::RobotDescription description_;
    SimulatorConfig config_;
    Pacing pacing_;
    std::unique_ptr<Simulator> simulator_;
    std::unique_ptr<Simulator> retired_; ///< released while in use: destroyed once out of it
    int inSimulator_ = 0;
    QTimer realTime_;
    bool pumpQueued_ = false;
    std::vector<Disturbance> disturbances_;
    std::shared_ptr<DisturbanceInbox> inbox_;
};

} // namespace zmp::sim
