#include "openfoam_fluid_node/foam/RailcosimCoupling.H"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "fvMesh.H"
#include "Pstream.H"
#include "IFstream.H"
#include "OSspecific.H"

#include "openfoam_fluid_node/bridge/FolderDigest.hpp"

namespace Foam
{
namespace functionObjects
{
defineTypeNameAndDebug(RailcosimCoupling, 0);
addToRunTimeSelectionTable(functionObject, RailcosimCoupling, dictionary);
} // namespace functionObjects
} // namespace Foam

namespace
{

// Command kinds as labels for the scatter to all ranks.
enum : Foam::label { kAdvance = 0, kFinish = 1, kAbort = 2, kCheckpoint = 3, kPrune = 4 };

// The file of our exact step state in a checkpoint time folder (each rank's), and its format.
const char* const kStateFile = "railcosimCheckpoint";
const Foam::label kStateVersion = 1;

// Header of a checkpoint state file: its step and whether the time was a regular write time.
struct StateHeader
{
    bool valid = false;
    Foam::label step = -1;
    bool regular = false;
    Foam::label ranks = 0;
};

StateHeader readHeader(Foam::Istream& is)
{
    StateHeader h;
    Foam::word magic;
    Foam::label version = 0;
    Foam::label regular = 0;
    is >> magic >> version >> h.step >> regular >> h.ranks;
    h.valid = is.good() && magic == kStateFile && version == kStateVersion;
    h.regular = regular != 0;
    return h;
}

// A rank's digest as text (64-bit values do not fit a label) for the gather to rank 0.
Foam::string digestText(const railcosim::openfoam::bridge::FolderDigest& d)
{
    return Foam::string
    (
        std::to_string(d.digest) + " " + std::to_string(d.bytes) + " " + std::to_string(d.files)
    );
}

railcosim::openfoam::bridge::FolderDigest digestOf(const std::string& text)
{
    railcosim::openfoam::bridge::FolderDigest d;
    std::istringstream in(text);
    in >> d.digest >> d.bytes >> d.files;
    return d;
}

// Every rank's folder digest, or its error, gathered to rank 0 (collective: every rank calls
// it). On rank 0: the digests combined in rank order, or the first rank that failed and why.
struct RankDigests
{
    bool ok = true;
    int failedRank = -1;
    std::string error;
    railcosim::openfoam::bridge::FolderDigest all;
};

RankDigests gatherDigests(const std::string& error, const railcosim::openfoam::bridge::FolderDigest& d)
{
    using Foam::Pstream;
    Foam::List<Foam::string> outcome(Pstream::nProcs());
    outcome[Pstream::myProcNo()] =
        error.empty() ? Foam::string("ok " + digestText(d)) : Foam::string(error);
    Pstream::gatherList(outcome);
    RankDigests r;
    if (!Pstream::master()) return r;
    std::vector<railcosim::openfoam::bridge::FolderDigest> ranks;
    forAll(outcome, rank)
    {
        const std::string& o = outcome[rank];
        if (o.compare(0, 3, "ok ") != 0)
        {
            r.ok = false;
            r.failedRank = rank;
            r.error = o;
            return r;
        }
        ranks.push_back(digestOf(o.substr(3)));
    }
    r.all = railcosim::openfoam::bridge::FolderDigest::combine(ranks);
    return r;
}

// A fatal solver error ends the process through exit(), which runs no function-object
// destructor: without this hook the protocol thread would wait for the step's loads until its
// timeout before it told the coupler. Only an exit hook reaches the bridge then, hence this one
// process-wide pointer (rank 0; set while the bridge runs).
::railcosim::openfoam::bridge::CouplingBridge* bridgeAtExit = nullptr;

void abandonBridgeAtExit()
{
    if (bridgeAtExit)
    {
        std::cerr << "openfoam_fluid_node: the OpenFOAM solver is exiting; telling the coupler"
                  << std::endl;
        bridgeAtExit->abandon();
        bridgeAtExit = nullptr;
    }
}

// One command of the coupler as every rank sees it (scattered from rank 0).
struct CommandMessage
{
    Foam::label kind = kAbort;
    bool restoreFirst = false;
    Foam::scalar t_s = 0;
    Foam::scalar dt_s = 0;
    Foam::label step = 0;
    Foam::label iteration = 0;
    Foam::string reason;
};

// Collective: rank 0 waits for the bridge's next command (an error is an Abort), every rank
// gets it. Rank 0 takes the kinematics of an Advance, Finish or Abort into `kinematics`.
CommandMessage receiveCommand
(
    railcosim::openfoam::bridge::CouplingBridge* bridge,
    Foam::List<Foam::scalar>& kinematics
)
{
    using Foam::Pstream;
    CommandMessage m;
    Foam::label restoreFirst = 0;
    if (Pstream::master())
    {
        ::railcosim::openfoam::bridge::BridgeCommand c;
        try
        {
            c = bridge->next();
        }
        catch (const std::exception& e)
        {
            c.kind = ::railcosim::openfoam::bridge::BridgeCommand::Kind::Abort;
            c.reason = e.what();
        }
        typedef ::railcosim::openfoam::bridge::BridgeCommand::Kind Kind;
        m.kind = c.kind == Kind::Advance ? kAdvance
               : c.kind == Kind::Finish ? kFinish
               : c.kind == Kind::Checkpoint ? kCheckpoint
               : c.kind == Kind::Prune ? kPrune : kAbort;
        restoreFirst = c.restoreFirst ? 1 : 0;
        m.t_s = c.t_s;
        m.dt_s = c.dt_s;
        m.step = c.step;
        m.iteration = c.iteration;
        m.reason = c.reason;
        if (m.kind != kCheckpoint && m.kind != kPrune)
        {
            kinematics = Foam::List<Foam::scalar>(c.kinematics.begin(), c.kinematics.end());
        }
    }
    Pstream::scatter(m.kind);
    Pstream::scatter(restoreFirst);
    Pstream::scatter(m.t_s);
    Pstream::scatter(m.dt_s);
    Pstream::scatter(m.step);
    Pstream::scatter(m.iteration);
    Pstream::scatter(m.reason);
    m.restoreFirst = restoreFirst != 0;
    return m;
}

// Collective: the digest of the start time folder as it is on disk, gathered to rank 0.
RankDigests digestStartFolder(const Foam::Time& time)
{
    std::string error;
    ::railcosim::openfoam::bridge::FolderDigest digest;
    try
    {
        digest = ::railcosim::openfoam::bridge::FolderDigest::of(time.timePath(), false);
    }
    catch (const std::exception& e)
    {
        error = e.what();
    }
    return gatherDigests(error, digest);
}

} // namespace

Foam::functionObjects::RailcosimCoupling::RailcosimCoupling
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    loads_(name + "Loads", runTime, dict),
    checkpoint_(mesh_)
{
    const scalar timeout_s = dict.lookupOrDefault<scalar>("timeout", 600);
    pRef_ = dict.lookupOrDefault<scalar>("pRef", 0);
    pName_ = dict.lookupOrDefault<word>("p", "p");
    verifyRedo_ = dict.lookupOrDefault<bool>("verifyRedo", false);
    if (dict.found("probes"))
    {
        const dictionary& probes = dict.subDict("probes");
        probeNames_ = probes.toc();
        probeCells_.setSize(probeNames_.size());
        forAll(probeNames_, i)
        {
            const point pt = probes.get<point>(probeNames_[i]);
            probeCells_[i] = mesh_.findCell(pt);
            if (returnReduce(probeCells_[i] >= 0 ? 1 : 0, sumOp<label>()) == 0)
            {
                FatalIOErrorInFunction(probes) << "railcosimCoupling: probe " << probeNames_[i]
                    << " at " << pt << " is outside the mesh" << exit(FatalIOError, 2);
            }
        }
    }
    const ::railcosim::openfoam::bridge::TimeFolderCheckpoint start = restoreAtStart();
    std::vector<double> loads0 = currentLoads();
    std::vector<double> probes0 = probePressures();
    // Rank 0 joins the run; a bad node option or case ends every rank with exit code 2 and a
    // one-line message (docs/protocol.md exit codes).
    label ok = 1;
    if (Pstream::master())
    {
        try
        {
            const char* args = std::getenv("RAILCOSIM_NODE_ARGS");
            if (!args)
            {
                throw std::runtime_error("RAILCOSIM_NODE_ARGS is not set (the node options "
                    "--run-id ID --domain N ...; start the solver with openfoam_fluid_node)");
            }
            std::vector<std::string> names;
            for (const word& n : loads_.carNames()) names.push_back(n);
            std::vector<std::string> probeNames;
            for (const word& n : probeNames_) probeNames.push_back(n);
            bridge_.reset
            (
                new ::railcosim::openfoam::bridge::CouplingBridge
                (
                    args, names, loads0, probeNames, probes0, timeout_s, start
                )
            );
        }
        catch (const std::exception& e)
        {
            std::cerr << "openfoam_fluid_node: error: " << e.what() << std::endl;
            ok = 0;
        }
        // postProcessing/<name>/coupling.dat is opened at the first Advance command
        // (openResultFiles): a restart the coupler refuses must not touch the first run's.
    }
    Pstream::scatter(ok);
    if (!ok)
    {
        Pstream::exit(2);
    }
    nextCommand();
    // Registered after the first command: by then the protocol thread has created Fast DDS's
    // static factory, so the hook runs before that factory's destructor (reverse order).
    if (Pstream::master() && bridge_)
    {
        static const bool registered = (std::atexit(&abandonBridgeAtExit) == 0);
        if (!registered)
        {
            WarningInFunction << "railcosimCoupling: no exit hook; a solver error is reported "
                "to the coupler only after the timeout" << endl;
        }
        bridgeAtExit = bridge_.get();
    }
}

Foam::functionObjects::RailcosimCoupling::~RailcosimCoupling()
{
    bridgeAtExit = nullptr;
    if (bridge_) bridge_->join();
}

std::vector<double> Foam::functionObjects::RailcosimCoupling::currentLoads()
{
    // Collective: every rank integrates its part, totals on all ranks; moments about each car's
    // current centre of gravity (nominal path plus this sub-iteration's displacement).
    loads_.integrateAt(time_.value(), kinematics_);
    std::vector<double> out;
    forAll(loads_.force(), i)
    {
        const vector& f = loads_.force()[i];
        const vector& m = loads_.moment()[i];
        out.insert(out.end(), {f.x(), f.y(), f.z(), m.x(), m.y(), m.z()});
    }
    return out;
}

std::vector<double> Foam::functionObjects::RailcosimCoupling::probePressures() const
{
    std::vector<double> out;
    if (probeNames_.empty()) return out;
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    forAll(probeNames_, i)
    {
        // A probe on a processor boundary may be found by two ranks: their mean.
        const label c = probeCells_[i];
        const scalar value = returnReduce(c >= 0 ? p[c] - pRef_ : 0.0, sumOp<scalar>());
        const label n = returnReduce(c >= 0 ? 1 : 0, sumOp<label>());
        out.push_back(value/n);
    }
    return out;
}

void Foam::functionObjects::RailcosimCoupling::nextCommand()
{
    for (;;)
    {
        const CommandMessage c = receiveCommand(bridge_.get(), kinematics_);
        if (c.kind == kCheckpoint || c.kind == kPrune)
        {
            answerCheckpointCommand(c.kind == kCheckpoint, c.step);
            continue;
        }
        // (Advance, Finish, Abort) the applied kinematics of the command.
        Pstream::scatter(kinematics_);
        if (c.kind == kAdvance && pruneAfter_ >= 0)
        {
            // The first step after a restart: every node restored the checkpoint and the
            // coupler dropped its later ones, so their time folders go now (not before: a
            // refused restart must leave them for a restart from a later checkpoint).
            pruneCheckpoints(0, pruneAfter_);
            pruneAfter_ = -1;
        }
        if (c.kind == kAdvance && Pstream::master() && !file_.valid())
        {
            openResultFiles();
        }
        if (c.kind == kFinish)
        {
            finishRun();
            return;
        }
        if (c.kind == kAbort)
        {
            abortRun(c.reason);
        }
        beginStep(c.restoreFirst, c.t_s, c.dt_s, c.step, c.iteration);
        return;
    }
}

void Foam::functionObjects::RailcosimCoupling::answerCheckpointCommand
(
    bool write,
    label step
)
{
    ::railcosim::openfoam::bridge::TimeFolderCheckpoint result;
    if (write)
    {
        result = writeCheckpoint();
    }
    else
    {
        pruneCheckpoints(step);
        result.ok = true;
    }
    if (Pstream::master()) bridge_->answerCheckpoint(result);
}

void Foam::functionObjects::RailcosimCoupling::finishRun()
{
    Time& runTime = const_cast<Time&>(time_);
    Info<< "railcosimCoupling: FINISH from the coupler at t = " << runTime.value() << endl;
    finished_ = true;
    if (checkpointIndex_ == runTime.timeIndex())
    {
        // This time folder is a checkpoint's (exact, binary, with its digest): writing it
        // again in the case's format would break it (a finished run can be extended).
        runTime.stopAt(Time::stopAtControls::saNoWriteNow);
        runTime.setEndTime(runTime.value());
    }
    else
    {
        runTime.writeAndEnd();
    }
}

void Foam::functionObjects::RailcosimCoupling::abortRun(const string& reason)
{
    // End the protocol thread before the process exits (exit() tears down Fast DDS's static
    // factory under a live participant otherwise), then every rank with exit code 3.
    if (Pstream::master())
    {
        bridgeAtExit = nullptr;
        bridge_.reset();
        std::cerr << "openfoam_fluid_node: run aborted: " << reason << std::endl;
    }
    Pstream::exit(3);
}

void Foam::functionObjects::RailcosimCoupling::beginStep
(
    bool restoreFirst,
    scalar t_s,
    scalar dt_s,
    label step,
    label iteration
)
{
    Time& runTime = const_cast<Time&>(time_);
    if (restoreFirst)
    {
        checkpoint_.restore();
    }
    else
    {
        checkpoint_.save();
    }
    // The coupler's clock and ours must agree at the step start (1e-9 of a step).
    if (mag(runTime.value() - t_s) > 1e-9*dt_s)
    {
        FatalErrorInFunction << "railcosimCoupling: step " << step << " starts at t = " << t_s
            << " s, the OpenFOAM run is at " << runTime.value() << " s (startTime must be 0, "
            << "or a checkpoint's time folder on a restart)" << exit(FatalError);
    }
    runTime.setDeltaT(dt_s, false);
    dt_ = dt_s;
    step_ = step;
    iteration_ = iteration;
}

void Foam::functionObjects::RailcosimCoupling::openResultFiles()
{
    const fileName dir = time_.globalPath()/"postProcessing"/name();
    mkDir(dir);
    // A restart continues the files (the rows of the abandoned part stay, after a note); a run
    // from time 0 that is not a restart writes them anew.
    file_.reset
    (
        new OFstream
        (
            dir/"coupling.dat", IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, restarted_
        )
    );
    if (restarted_)
    {
        file_() << "# restart from the checkpoint of step " << step_ << " (time folder "
                << time_.timeName().c_str() << ")" << nl;
    }
    file_() << "# step iteration time car Fx Fy Fz [N] Mx My Mz [N m] (moment about "
               "the CG) x y z [m] roll pitch yaw [rad] (applied displacement)" << nl;
    file_().precision(17);
    if (verifyRedo_)
    {
        redoFile_.reset
        (
            new OFstream
            (
                dir/"redoCheck.dat", IOstream::ASCII, IOstream::currentVersion,
                IOstream::UNCOMPRESSED, restarted_
            )
        );
        if (restarted_)
        {
            redoFile_() << "# restart from the checkpoint of step " << step_ << nl;
        }
        redoFile_() << "# step iteration identical maxAbsDifference (loads [N, N m] and "
                       "probes [Pa] of a pass run twice from the step start)" << nl;
        redoFile_().precision(17);
    }
}

bool Foam::functionObjects::RailcosimCoupling::execute()
{
    if (finished_) return true;
    if (!verifying_)
    {
        // Time::operator++ marks a write time once (writeTimeIndex), so only the first pass of
        // a step is written by the solver: write the redo passes too, so that the time folder
        // holds the last pass, the accepted one.
        if (iteration_ == 0)
        {
            writeStep_ = time_.writeTime();
        }
        else if (writeStep_ && !time_.writeTime())
        {
            const_cast<Time&>(time_).writeNow();
        }
    }
    std::vector<double> loads = currentLoads();
    std::vector<double> probes = probePressures();
    if (verifyRedo_)
    {
        std::vector<double> values(loads);
        values.insert(values.end(), probes.begin(), probes.end());
        if (!verifying_)
        {
            // Run this pass once more from the step start, with the same kinematics.
            firstRun_ = values;
            verifying_ = true;
            checkpoint_.restore();
            const_cast<Time&>(time_).setDeltaT(dt_, false);
            return true;
        }
        verifying_ = false;
        scalar maxDiff = 0;
        bool identical = values.size() == firstRun_.size();
        for (std::size_t i = 0; identical && i < values.size(); ++i)
        {
            // Bit for bit: == is false for a NaN, which is never identical.
            identical = values[i] == firstRun_[i];
        }
        for (std::size_t i = 0; i < values.size() && i < firstRun_.size(); ++i)
        {
            maxDiff = max(maxDiff, mag(values[i] - firstRun_[i]));
        }
        if (Pstream::master())
        {
            redoFile_() << step_ << ' ' << iteration_ << ' ' << (identical ? 1 : 0) << ' '
                        << maxDiff << nl;
            redoFile_().flush();
        }
    }
    if (Pstream::master())
    {
        forAll(loads_.carNames(), i)
        {
            file_() << step_ << ' ' << iteration_ << ' ' << time_.value() << ' '
                    << loads_.carNames()[i];
            for (label j = 0; j < 6; ++j) file_() << ' ' << loads[6*i + j];
            // The applied displacement of this car (the input of the answer).
            for (label j = 0; j < 6; ++j)
            {
                file_() << ' ' << (kinematics_.size() > 18*i + j ? kinematics_[18*i + j] : 0.0);
            }
            file_() << nl;
        }
        file_().flush();
        bridge_->answer(loads, probes);
    }
    nextCommand();
    return true;
}

::railcosim::openfoam::bridge::TimeFolderCheckpoint
Foam::functionObjects::RailcosimCoupling::writeCheckpoint()
{
    const auto t0 = std::chrono::steady_clock::now();
    ::railcosim::openfoam::bridge::TimeFolderCheckpoint result;
    result.timeName = time_.timeName();
    result.time_s = time_.value();
    result.ranks = Pstream::nProcs();
    // The accepted state is the current one: take it as the step state to write.
    checkpoint_.save();
    checkpointIndex_ = time_.timeIndex();
    // A regular write time keeps its folder when the checkpoint is pruned.
    const bool regular = writeStep_;
    std::string error;
    ::railcosim::openfoam::bridge::FolderDigest digest;
    try
    {
        // OpenFOAM's own time folder, binary whatever the case's writeFormat (exact values):
        // what the solver reads at a restart (AUTO_WRITE fields, moving points, meshPhi, V0).
        if (!time_.writeTimeDict()
         || !time_.objectRegistry::writeObject
            (
                IOstream::BINARY, IOstream::currentVersion, IOstream::UNCOMPRESSED, true
            ))
        {
            throw std::runtime_error("OpenFOAM could not write time folder " + time_.timeName());
        }
        const fileName uniform = time_.timePath()/"uniform";
        mkDir(uniform);
        {
            OFstream os(uniform/kStateFile, IOstream::BINARY);
            os << word(kStateFile) << token::SPACE << kStateVersion << token::SPACE << step_
               << token::SPACE << label(regular ? 1 : 0) << token::SPACE << Pstream::nProcs()
               << nl << probeCells_ << nl;
            checkpoint_.write(os);
            os.flush();
            if (!os.good())
            {
                throw std::runtime_error("cannot write " + (uniform/kStateFile));
            }
        }
        digest = ::railcosim::openfoam::bridge::FolderDigest::of(time_.timePath(), true);
    }
    catch (const std::exception& e)
    {
        error = e.what();
    }
    // Every rank's outcome to rank 0, in rank order.
    const RankDigests gathered = gatherDigests(error, digest);
    if (Pstream::master())
    {
        result.ok = gathered.ok;
        if (!gathered.ok)
        {
            result.error = "time folder " + result.timeName + " on MPI rank "
                + std::to_string(gathered.failedRank) + ": " + gathered.error;
        }
        if (result.ok)
        {
            const ::railcosim::openfoam::bridge::FolderDigest& all = gathered.all;
            result.digest = all.digest;
            result.bytes = all.bytes;
            Info<< "railcosimCoupling: checkpoint of step " << step_ << ": time folder "
                << result.timeName.c_str() << " (" << label(all.files) << " files, "
                << scalar(all.bytes) << " bytes) written in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
                << " s" << endl;
        }
    }
    return result;
}

void Foam::functionObjects::RailcosimCoupling::pruneCheckpoints
(
    label keepFrom,
    label after
) const
{
    // Every rank its own folders (processorK/ in a decomposed case).
    const fileNameList times(readDir(time_.path(), fileName::DIRECTORY));
    // A state file without a readable header is a checkpoint a killed solver left half
    // written (or a damaged one): it goes when its time is before the oldest kept checkpoint's,
    // or after the restored one's (after >= 0). The oldest kept time first.
    scalar oldestKept = GREAT;
    fileNameList unreadable;
    for (const fileName& t : times)
    {
        const fileName file = time_.path()/t/"uniform"/kStateFile;
        if (!isFile(file)) continue;
        StateHeader h;
        {
            IFstream is(file, IOstream::BINARY);
            h = readHeader(is);
        }
        scalar value = 0;
        if (!h.valid)
        {
            if (readScalar(t, value)) unreadable.append(t);
            continue;
        }
        const bool current = t == time_.timeName() && after < 0;  // kept
        const bool old = !current && h.step < keepFrom;
        const bool abandoned = !current && after >= 0 && h.step > after;
        if (!old && !abandoned)
        {
            if (readScalar(t, value)) oldestKept = min(oldestKept, value);
            continue;
        }
        if (h.regular)
        {
            rm(file);  // a regular write time stays, without the checkpoint's mark
        }
        else
        {
            rmDir(time_.path()/t, true);
        }
    }
    for (const fileName& t : unreadable)
    {
        if (t == time_.timeName()) continue;
        const scalar value = readScalar(t);
        const bool old = keepFrom > 0 && value < oldestKept;
        const bool abandoned = after >= 0 && value > time_.value();
        if (old || abandoned)
        {
            rmDir(time_.path()/t, true);
        }
    }
}

::railcosim::openfoam::bridge::TimeFolderCheckpoint
Foam::functionObjects::RailcosimCoupling::restoreAtStart()
{
    const auto t0 = std::chrono::steady_clock::now();
    ::railcosim::openfoam::bridge::TimeFolderCheckpoint start;
    const fileName file = time_.timePath()/"uniform"/kStateFile;
    const label here = isFile(file) ? 1 : 0;
    const label n = returnReduce(here, sumOp<label>());
    if (n == 0) return start;  // not a checkpoint's folder: an ordinary start
    if (n != Pstream::nProcs())
    {
        FatalErrorInFunction << "railcosimCoupling: the start time folder "
            << time_.timeName() << " is a checkpoint's on " << n << " of "
            << Pstream::nProcs() << " MPI ranks (a partial checkpoint)" << exit(FatalError, 2);
    }
    // The digest first, of the folder as it is on disk (nothing is written into it here).
    const RankDigests gathered = digestStartFolder(time_);
    const label step = readCheckpointState(file);
    // Checkpoints of a later part of the first run are abandoned, but only once the restart
    // is confirmed: pruned at the first Advance command (nextCommand).
    pruneAfter_ = step;
    restarted_ = true;
    // Every rank's state must be of the same step (a folder mixed from two checkpoints is not).
    const label firstStep = returnReduce(step, minOp<label>());
    const label lastStep = returnReduce(step, maxOp<label>());
    start.timeName = time_.timeName();
    start.time_s = time_.value();
    start.ranks = Pstream::nProcs();
    if (Pstream::master())
    {
        start.ok = gathered.ok;
        if (!gathered.ok)
        {
            // The rank's own error goes to the coupler (RendezvousFluidModel::restoreState).
            start.error = "the OpenFOAM run could not read the checkpoint's time folder "
                + start.timeName + " on MPI rank " + std::to_string(gathered.failedRank) + ": "
                + gathered.error;
        }
        if (start.ok && firstStep != lastStep)
        {
            start.ok = false;
            start.error = "the checkpoint's time folder " + start.timeName + " holds the state "
                "of step " + std::to_string(firstStep) + " on one MPI rank and of step "
                + std::to_string(lastStep) + " on another (a folder mixed from two checkpoints)";
        }
        start.digest = gathered.all.digest;
        start.bytes = gathered.all.bytes;
        Info<< "railcosimCoupling: restored the checkpoint of step " << step
            << " from time folder " << start.timeName.c_str() << " (t = "
            << std::to_string(start.time_s).c_str() << " s, " << scalar(start.bytes)
            << " bytes) in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s (after the solver read it)" << endl;
    }
    step_ = step;
    return start;
}

Foam::label Foam::functionObjects::RailcosimCoupling::readCheckpointState(const fileName& file)
{
    IFstream is(file, IOstream::BINARY);
    const StateHeader h = readHeader(is);
    if (!h.valid || h.ranks != Pstream::nProcs())
    {
        FatalIOErrorInFunction(is) << "railcosimCoupling: " << file
            << " is not a checkpoint state of this node for " << Pstream::nProcs()
            << " MPI ranks" << exit(FatalIOError, 2);
    }
    is >> probeCells_;
    if (probeCells_.size() != probeNames_.size())
    {
        FatalIOErrorInFunction(is) << "railcosimCoupling: " << file << " has "
            << probeCells_.size() << " probes, the function object " << probeNames_.size()
            << exit(FatalIOError, 2);
    }
    checkpoint_.read(is);
    // Fields (all old-time levels), overset cell types and the exact time of the checkpoint.
    checkpoint_.restore(true);
    return h.step;
}
