/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::absorptionModel

Description
    Run-time selectable absorption of the laser: the share of the beam's
    power that the metal keeps, apart from where the heat source deposits
    it (the beam's shape and how it meets the metal: heatSourceModel), as
    AdditiveFOAM separates the two. `constant` is a measured or assessed
    absorptivity; a model that follows the light (Fresnel absorption with
    reflections, ray-traced) would predict it instead.

    In constant/heatSourceProperties:

        absorption      constant;
        absorptivity    0.7;        // constant: cite the source in the case

\*---------------------------------------------------------------------------*/

#ifndef absorptionModel_H
#define absorptionModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class absorptionModel
{
public:

    TypeName("absorptionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        absorptionModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    // The model named by dict's `absorption` entry.
    static autoPtr<absorptionModel> New(const dictionary& dict);

    virtual ~absorptionModel() = default;

    // The share of the beam's power that the metal absorbs, in [0, 1].
    virtual scalar absorbedFraction() const = 0;
};

} // End namespace Foam

#endif
