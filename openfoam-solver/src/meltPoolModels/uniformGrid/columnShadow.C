#include "columnShadow.H"

Foam::columnShadow::columnShadow
(
    const uniformGrid& grid,
    const vector& direction,
    const dictionary& dict,
    const word& entry
)
:
    grid_(grid),
    axis_(0),
    towardsMin_(false)
{
    bool alongAxis = false;
    for (Foam::direction a = 0; a < 3 && !alongAxis; ++a)
    {
        if (mag(direction[a]) > 1 - 1e-9)
        {
            axis_ = a;
            towardsMin_ = direction[a] < 0;
            alongAxis = true;
        }
    }
    if (!alongAxis)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << entry << "' " << direction << " in " << dict.name()
            << " must lie along an axis of the mesh, e.g. (0 0 -1): its light"
            << " travels along the mesh's grid lines" << exit(FatalIOError);
    }
    if (!grid_.active(axis_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << entry << "' " << direction << " in " << dict.name()
            << " lies along the empty direction of this 2-D mesh"
            << exit(FatalIOError);
    }
}


Foam::FixedList<Foam::label, 3> Foam::columnShadow::reach() const
{
    FixedList<label, 3> cells(0);
    cells[axis_] = grid_.n(axis_);
    return cells;
}


Foam::scalarField Foam::columnShadow::reaching
(
    const scalarField& gridAlpha,
    const label skip
) const
{
    scalarField result(gridAlpha.size(), Zero);
    const direction d = axis_;
    const direction t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    const label nd = grid_.n(d);
    // transmitted[r]: the fraction past the first r cells of the column
    List<scalar> transmitted(nd + 1);
    FixedList<label, 3> c;
    for (const label i1 : grid_.around(t1, 0))
    {
        c[t1] = i1;
        for (const label i2 : grid_.around(t2, 0))
        {
            c[t2] = i2;
            transmitted[0] = 1;
            for (label r = 0; r < nd; ++r)
            {
                c[d] = towardsMin_ ? nd - 1 - r : r;
                const label g = grid_.index(c[0], c[1], c[2]);
                const scalar metal = min(max(gridAlpha[g], scalar(0)), scalar(1));
                transmitted[r + 1] = transmitted[r]*(1 - metal);
                result[g] = transmitted[max(r - skip, 0)];
            }
        }
    }
    return result;
}
