"""The random seeds of each layer's raking: primes above 10000, all
different (in.rake's insertion and size-class generators)."""


def primes_from(start):
    candidate = max(start, 10007)
    while True:
        if candidate % 2 and all(candidate % d for d in range(3, int(candidate ** 0.5) + 1, 2)):
            yield candidate
        candidate += 1


# Replicate r >= 1 of the raking (the bed statistics) takes its primes from
# first + r * REPLICATE_STRIDE on: a sequence that would reach the next one
# only after some 29,000 layers (2 primes a layer, ~1 in 17 numbers near
# 3e7 prime), so that no two rakes of a study share a seed.
REPLICATE_STRIDE = 10 ** 6


def layer_seeds(first, layer_number, replicate=0):
    """(insertion seed, size-class seed) of layer layer_number (1-based),
    raking `replicate` (0: the bed that is melted): the next two primes of
    the sequence from `first` (+ replicate x REPLICATE_STRIDE) for each layer."""
    primes = primes_from(first + replicate * REPLICATE_STRIDE)
    for _ in range(2 * (layer_number - 1)):
        next(primes)
    return next(primes), next(primes)
