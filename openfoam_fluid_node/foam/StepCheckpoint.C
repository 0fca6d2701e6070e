#include "openfoam_fluid_node/foam/StepCheckpoint.H"

#include "cellCellStencilObject.H"

#include "Time.H"

namespace
{

// An old-time level of another field ("p_0" of "p"): saved as a level of that field.
template<class GeoField>
bool isOldTimeLevel(const Foam::fvMesh& mesh, const Foam::word& name)
{
    const auto n = name.size();
    return n > 2 && name[n - 2] == '_' && name[n - 1] == '0'
        && mesh.foundObject<GeoField>(name.substr(0, n - 2));
}

// The old-time level of f without the side effect of oldTime(): when f's time index is not
// the current one, oldTime() first shifts the levels (storeOldTimes) and moves the index.
template<class GeoField>
GeoField& oldLevel(const GeoField& f)
{
    GeoField& g = const_cast<GeoField&>(f);
    const Foam::label index = g.timeIndex();
    g.timeIndex() = g.time().timeIndex();
    GeoField& old = const_cast<GeoField&>(f.oldTime());
    g.timeIndex() = index;
    return old;
}

} // namespace

template<class GeoField>
void Foam::railcosim::StepCheckpoint::saveAll(HashPtrTable<Levels<GeoField>>& store)
{
    store.clear();
    for (const word& name : mesh_.sortedNames<GeoField>())
    {
        if (isOldTimeLevel<GeoField>(mesh_, name)) continue;
        const GeoField& f = mesh_.lookupObject<GeoField>(name);
        // A field without an old-time level would get one on its first oldTime() call in
        // the step, as a copy of its values at that moment (after an update in the step, for
        // K of the compressible solvers), but a redo would find it: give it one now, as a
        // copy of the step-start values, so the first pass and every redo agree.
        if (f.nOldTimes() == 0) oldLevel(f);
        autoPtr<Levels<GeoField>> levels(new Levels<GeoField>());
        const label nLevels = f.nOldTimes() + 1;
        levels->internal.setSize(nLevels);
        levels->boundary.setSize(nLevels);
        levels->timeIndex.setSize(nLevels);
        const GeoField* level = &f;
        for (label i = 0; i < nLevels; ++i)
        {
            levels->internal[i] = level->primitiveField();
            const auto& bf = level->boundaryField();
            levels->boundary[i].setSize(bf.size());
            forAll(bf, patchi)
            {
                levels->boundary[i][patchi] = bf[patchi];
            }
            levels->timeIndex[i] = level->timeIndex();
            if (i + 1 < nLevels) level = &oldLevel(*level);
        }
        store.set(name, levels.ptr());
    }
}

template<class GeoField>
void Foam::railcosim::StepCheckpoint::restoreAll
(
    const HashPtrTable<Levels<GeoField>>& store,
    bool createLevels
)
{
    forAllConstIters(store, iter)
    {
        GeoField* f = mesh_.getObjectPtr<GeoField>(iter.key());
        if (!f) continue;  // removed since the save: nothing to restore
        const Levels<GeoField>& levels = *iter.val();
        if (createLevels)
        {
            // A field read from a time folder has no old-time level yet: give it the saved ones.
            const GeoField* level = f;
            for (label i = 1; i < levels.timeIndex.size(); ++i) level = &oldLevel(*level);
        }
        // The levels now, before any value is written (fields may have gained levels since).
        const label nLevels = min(levels.timeIndex.size(), f->nOldTimes() + 1);
        List<GeoField*> level(nLevels, f);
        for (label i = 1; i < nLevels; ++i) level[i] = &oldLevel(*level[i - 1]);
        forAll(level, i)
        {
            // With the time index of now, writing the values shifts no old-time level.
            level[i]->timeIndex() = mesh_.time().timeIndex();
            level[i]->primitiveFieldRef() = levels.internal[i];
            auto& bf = level[i]->boundaryFieldRef();
            forAll(bf, patchi)
            {
                // == sets the values of fixed-value patches too (= would keep them).
                bf[patchi] == levels.boundary[i][patchi];
            }
        }
        forAll(level, i)
        {
            level[i]->timeIndex() = levels.timeIndex[i];
        }
    }
}

namespace
{

// The overset stencil of the mesh, or nullptr for a mesh without one (never creates it).
const Foam::cellCellStencilObject* oversetStencil(const Foam::fvMesh& mesh)
{
    return mesh.thisDb().foundObject<Foam::cellCellStencilObject>
    (
        Foam::cellCellStencilObject::typeName
    )
        ? &mesh.thisDb().lookupObject<Foam::cellCellStencilObject>
          (
              Foam::cellCellStencilObject::typeName
          )
        : nullptr;
}

} // namespace

void Foam::railcosim::StepCheckpoint::save()
{
    if (const cellCellStencilObject* s = oversetStencil(mesh_))
    {
        oversetCellTypes_ = s->cellTypes();
    }
    time_ = mesh_.time().value();
    timeIndex_ = mesh_.time().timeIndex();
    points_ = mesh_.points();
    saveAll(volScalar_);
    saveAll(volVector_);
    saveAll(volSymmTensor_);
    saveAll(volTensor_);
    saveAll(surfaceScalar_);
    saveAll(surfaceVector_);
    saved_ = true;
}

void Foam::railcosim::StepCheckpoint::restore(bool atRestart)
{
    if (!saved_)
    {
        FatalErrorInFunction << "railcosim: restore without a saved step state"
            << exit(FatalError);
    }
    if (points_.size() != mesh_.nPoints())
    {
        FatalErrorInFunction << "railcosim: the mesh changed its topology within a step"
            << exit(FatalError);
    }
    if (atRestart && mesh_.points() != points_)
    {
        FatalErrorInFunction << "railcosim: the mesh points of time folder "
            << mesh_.time().timeName() << " are not those of the checkpoint (points written "
            << "in ascii, or the folder was changed)" << exit(FatalError);
    }
    if (mesh_.points() != points_)
    {
        // Same time index as the first pass: oldPoints and V0 stay those of the step start.
        const_cast<fvMesh&>(mesh_).movePoints(points_);
    }
    if (const cellCellStencilObject* s = oversetStencil(mesh_))
    {
        // The stencil has no setter: its cell types are written in place (same size: the
        // topology is unchanged). The other stencil data of this pose are recomputed from them
        // and the geometry when the step moves the mesh again.
        labelUList& types = const_cast<labelUList&>(s->cellTypes());
        if (types.size() == oversetCellTypes_.size())
        {
            types.deepCopy(oversetCellTypes_);
        }
    }
    restoreAll(volScalar_, atRestart);
    restoreAll(volVector_, atRestart);
    restoreAll(volSymmTensor_, atRestart);
    restoreAll(volTensor_, atRestart);
    restoreAll(surfaceScalar_, atRestart);
    restoreAll(surfaceVector_, atRestart);
    const_cast<Time&>(mesh_.time()).setTime(time_, timeIndex_);
}

template<class GeoField>
void Foam::railcosim::StepCheckpoint::writeAll
(
    Ostream& os,
    const HashPtrTable<Levels<GeoField>>& store
)
{
    const wordList names(store.sortedToc());
    os << names.size() << nl;
    for (const word& name : names)
    {
        const Levels<GeoField>& levels = *store[name];
        os << name << nl << levels.internal << nl << levels.boundary << nl << levels.timeIndex
           << nl;
    }
}

template<class GeoField>
void Foam::railcosim::StepCheckpoint::readAll
(
    Istream& is,
    HashPtrTable<Levels<GeoField>>& store
)
{
    store.clear();
    label n = 0;
    is >> n;
    for (label i = 0; i < n && is.good(); ++i)
    {
        word name;
        autoPtr<Levels<GeoField>> levels(new Levels<GeoField>());
        is >> name >> levels->internal >> levels->boundary >> levels->timeIndex;
        if (levels->internal.size() != levels->timeIndex.size()
         || levels->boundary.size() != levels->timeIndex.size())
        {
            FatalIOErrorInFunction(is) << "railcosim: checkpoint of field " << name
                << " is malformed" << exit(FatalIOError);
        }
        store.set(name, levels.ptr());
    }
}

void Foam::railcosim::StepCheckpoint::write(Ostream& os) const
{
    if (!saved_)
    {
        FatalErrorInFunction << "railcosim: write without a saved step state"
            << exit(FatalError);
    }
    // One-element lists: a binary stream writes list contents as raw bits (exact doubles).
    os << scalarList(1, time_) << nl << timeIndex_ << nl << points_ << nl
       << oversetCellTypes_ << nl;
    writeAll(os, volScalar_);
    writeAll(os, volVector_);
    writeAll(os, volSymmTensor_);
    writeAll(os, volTensor_);
    writeAll(os, surfaceScalar_);
    writeAll(os, surfaceVector_);
}

void Foam::railcosim::StepCheckpoint::read(Istream& is)
{
    scalarList t;
    is >> t >> timeIndex_ >> points_ >> oversetCellTypes_;
    if (t.size() != 1)
    {
        FatalIOErrorInFunction(is) << "railcosim: malformed checkpoint" << exit(FatalIOError);
    }
    time_ = t[0];
    readAll(is, volScalar_);
    readAll(is, volVector_);
    readAll(is, volSymmTensor_);
    readAll(is, volTensor_);
    readAll(is, surfaceScalar_);
    readAll(is, surfaceVector_);
    if (!is.good())
    {
        FatalIOErrorInFunction(is) << "railcosim: the checkpoint is truncated"
            << exit(FatalIOError);
    }
    if (points_.size() != mesh_.nPoints())
    {
        FatalIOErrorInFunction(is) << "railcosim: the checkpoint has " << points_.size()
            << " mesh points, the mesh " << mesh_.nPoints() << exit(FatalIOError);
    }
    saved_ = true;
}

Foam::label Foam::railcosim::StepCheckpoint::nFields() const
{
    return volScalar_.size() + volVector_.size() + volSymmTensor_.size() + volTensor_.size()
        + surfaceScalar_.size() + surfaceVector_.size();
}
