// The link from a match to the experiment game it was played for (the match
// object's `experiment`: {id, arm, game}), shown on the matches list and the
// match's page; null for a match of its own.

import { el } from './dom.js';

export function experiment_link(match) {
  const game = match?.experiment;
  if (!game) return null;
  return el('a', { href: `#/experiments/${game.id}`, 'data-key': `experiment-${match.id}`,
    dataset: { experiment: game.id, arm: game.arm, game: game.game },
    title: `game ${game.game} of arm ${game.arm} of experiment #${game.id}` }, `Experiment #${game.id}`);
}
