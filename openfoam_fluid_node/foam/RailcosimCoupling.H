/*---------------------------------------------------------------------------*\
  railcosim: the OpenFOAM run in the fluid role of a coupled run over DDS (docs/protocol.md).

  Function object `railcosimCoupling`. MPI rank 0 joins the run through
  ::railcosim::openfoam::CouplingBridge (dds::SolverNode on its own thread; node arguments from
  the environment variable RAILCOSIM_NODE_ARGS, as run_case.sh gives them to a fluid node);
  every decision is scattered to all ranks. Call sequence inside Time::run():
    construction (t0): loads at t0 -> bridge -> first command
    execute() after every time step: loads -> answer -> next command, which is
      Advance (new step: save the step start; redo: restore it, StepCheckpoint), Finish
      (write and end the run) or Abort (fatal error).
  The time step is the coupler's dt. Loads are those of `railcosimLoads` (same `cars`,
  `rho`, `pRef` entries). Optional `probes { name (x y z); ... }` [m]: the gauge pressure
  p - pRef of the cell containing each point, published with the per-car loads as channels
  (as fluid_node's: <probe>_p_pa, <car>_fx_n ...). Rank 0 appends `step iteration time car Fx Fy Fz Mx My Mz` (17
  digits) and the car's applied displacement (x y z roll pitch yaw) for every answer to
  postProcessing/<name>/coupling.dat.
  Car motion: the railcosimCar solid-body motion function reads kinematics().
  Restart (docs/restart.md): a Checkpoint command writes the accepted state as the time folder
  of the current time on every rank (binary, all AUTO_WRITE fields and the moving points) plus
  uniform/railcosimCheckpoint (the exact step state of StepCheckpoint: every registered field
  with its old-time levels, the overset cell types, the exact time; the probe cells), fsyncs it
  and answers its digest over all ranks. A run started from such a folder restores that state
  at construction, before its first command; coupling.dat is opened (appended to) and the
  abandoned later checkpoint folders are pruned only at the first Advance, once every node
  restored (a refused restart leaves both as they were, issue #15).
\*---------------------------------------------------------------------------*/
#ifndef railcosim_RailcosimCoupling_H
#define railcosim_RailcosimCoupling_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "openfoam_fluid_node/foam/RailcosimLoads.H"
#include "openfoam_fluid_node/foam/StepCheckpoint.H"

#include "openfoam_fluid_node/bridge/CouplingBridge.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderCheckpoint.hpp"

namespace Foam
{
namespace functionObjects
{

class RailcosimCoupling : public fvMeshFunctionObject
{
public:
    TypeName("railcosimCoupling");

    RailcosimCoupling(const word& name, const Time& runTime, const dictionary& dict);
    RailcosimCoupling(const RailcosimCoupling&) = delete;
    void operator=(const RailcosimCoupling&) = delete;
    virtual ~RailcosimCoupling();

    //- The dictionary is read once, at construction.
    virtual bool read(const dictionary&) { return true; }
    //- End of a time step: answer the coupler and apply its next command.
    virtual bool execute();
    virtual bool write() { return true; }

    //- Applied kinematics of the current sub-iteration, 18 per car (pos, vel, acc; x y z
    //  roll pitch yaw; track frame, displacement from the nominal path). Empty before the
    //  first command. Read by the railcosimCar motion function.
    const List<scalar>& kinematics() const { return kinematics_; }

private:
    //- Loads of all cars at the current time, 6 per car (force, moment about the CG).
    std::vector<double> currentLoads();
    //- Gauge pressures at the probes [Pa] (collective).
    std::vector<double> probePressures() const;
    //- Rank 0 waits for the next command; all ranks apply it (Checkpoint and Prune are
    //  answered here, and the next command is waited for).
    void nextCommand();
    //- Collective: a Checkpoint (write) or Prune command, answered on rank 0.
    void answerCheckpointCommand(bool write, label step);
    //- The Finish command: write (unless this time is a checkpoint's) and end the run.
    void finishRun();
    //- The Abort command: end the protocol thread, then every rank with exit code 3.
    void abortRun(const string& reason);
    //- An Advance command: save or restore the step start, check the clock, take dt.
    void beginStep(bool restoreFirst, scalar t_s, scalar dt_s, label step, label iteration);
    //- Collective: writes the checkpoint time folder of the current (accepted) time.
    ::railcosim::openfoam::bridge::TimeFolderCheckpoint writeCheckpoint();
    //- Collective: deletes the checkpoint time folders of steps before keepFrom (after
    //  `after` too, when >= 0: those of a later, abandoned part of the run). A folder whose
    //  state file has no readable header (a solver killed while writing it) goes when its time
    //  is before the oldest kept checkpoint's (after the current time, when after >= 0).
    void pruneCheckpoints(label keepFrom, label after = -1) const;
    //- Rank 0: opens postProcessing/<name>/coupling.dat (and redoCheck.dat) at the first
    //  Advance command; appended to on a restart (start from a checkpoint), so a restart the
    //  coupler refuses (no Advance ever comes) leaves the first run's files untouched.
    void openResultFiles();
    //- Collective: if the run starts from a checkpoint time folder, restores its state.
    ::railcosim::openfoam::bridge::TimeFolderCheckpoint restoreAtStart();
    //- Reads this rank's checkpoint state file (probe cells, step state) and restores it;
    //  returns its step.
    label readCheckpointState(const fileName& file);

    RailcosimLoads loads_;
    railcosim::StepCheckpoint checkpoint_;
    std::unique_ptr<::railcosim::openfoam::bridge::CouplingBridge> bridge_;  // rank 0 only
    autoPtr<OFstream> file_;
    wordList probeNames_;
    labelList probeCells_;  //- local cell of each probe, -1 on the other ranks
    scalar pRef_ = 0;
    word pName_ = "p";
    label step_ = -1;
    label iteration_ = -1;
    bool finished_ = false;
    label checkpointIndex_ = -1;  //- time index of the last checkpoint time folder written
    //- A run started from a checkpoint time folder (restoreAtStart; the result files are
    //  appended to).
    bool restarted_ = false;
    //- Step of the restored checkpoint whose later checkpoint folders are still to be pruned
    //  (-1: none): at the first Advance, once every node restored (the coupler drops its later
    //  checkpoints then too), never before: a refused restart keeps them.
    label pruneAfter_ = -1;
    bool writeStep_ = false;  //- the current step ends at a regular write time
    List<scalar> kinematics_;
    scalar dt_ = 0;  //- [s] of the current step
    //- Self-check of the redo (dictionary entry verifyRedo, default no): every pass is run a
    //  second time from the restored step start with the same kinematics, and its loads and
    //  probe values must be bit-identical to the first run's (postProcessing/<name>/redoCheck.dat).
    bool verifyRedo_ = false;
    bool verifying_ = false;
    std::vector<double> firstRun_;
    autoPtr<OFstream> redoFile_;
};

} // namespace functionObjects
} // namespace Foam

#endif
