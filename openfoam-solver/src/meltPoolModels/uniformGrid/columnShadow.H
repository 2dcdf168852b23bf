/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::columnShadow

Description
    How much of a parallel light along one axis of a uniformGrid reaches
    each cell past the metal it meets first: the grid's columns along the
    axis are marched from where the light enters, and each cell passes on
    the fraction 1 - alpha of what reaches it (Beer-Lambert in the metal
    fraction, which is the share of the column's cross-section the metal
    covers). Used by the laser (the power a cell takes is what reaches it
    times its alpha: the rest of the column is in its shadow) and by the
    surface heat losses (a surface loses heat only where it sees the
    surroundings).

\*---------------------------------------------------------------------------*/

#ifndef columnShadow_H
#define columnShadow_H

#include "uniformGrid.H"

namespace Foam
{

class columnShadow
{
    const uniformGrid& grid_;
    direction axis_;
    bool towardsMin_;

public:

    // `direction` (normalised): the way the light travels; it must lie
    // along an active axis of the grid, or a FatalIOError names `entry` of
    // `dict`.
    columnShadow
    (
        const uniformGrid& grid,
        const vector& direction,
        const dictionary& dict,
        const word& entry
    );

    direction axis() const { return axis_; }

    // What reaching() reads of the metal fraction around this rank's
    // cells: their whole columns along the axis, nothing beside them.
    FixedList<label, 3> reach() const;

    // Per cell of the columns through this rank's cells, from the metal
    // fraction gathered with reach() (uniformGrid::gather): the fraction
    // of the light that reaches the cell past the metal of the cells
    // before it, leaving out the `skip` cells just before it (0: all of
    // them); zero in the other cells of the grid.
    scalarField reaching(const scalarField& gridAlpha, const label skip = 0) const;
};

} // End namespace Foam

#endif
