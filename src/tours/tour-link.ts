// The tour keys of a link: ?tour=<chapter>&step=<n> (step from 1; absent = 1). Pure: which
// chapters exist is the tour data's business (tours.ts, in the lazy chunk).

export interface TourLink {
  readonly chapter: number;
  /** 1-based */
  readonly step: number;
}

const positiveInteger = (raw: string | null): number | null => (raw !== null && /^\d+$/.test(raw) && Number(raw) >= 1 ? Number(raw) : null);

/** The tour a link asks for, or null (no `tour` key); `warning` when a key is malformed. */
export function readTourLink(search: URLSearchParams): { link: TourLink | null; warning: string | null } {
  const rawTour = search.get('tour');
  if (rawTour === null) return { link: null, warning: null };
  const chapter = positiveInteger(rawTour);
  if (chapter === null) return { link: null, warning: `Ignored tour="${rawTour}": it must be a chapter number (1, 2 or 3).` };
  const rawStep = search.get('step');
  const step = rawStep === null ? 1 : positiveInteger(rawStep);
  if (step === null) return { link: { chapter, step: 1 }, warning: `Ignored step="${rawStep}": it must be a step number from 1; starting at step 1.` };
  return { link: { chapter, step }, warning: null };
}

/** The query of a tour step's link. */
export function tourQuery(link: TourLink): string {
  return `?tour=${link.chapter}&step=${link.step}`;
}
