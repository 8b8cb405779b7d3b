// Okabe-Ito colors (distinguishable with the common color-vision
// deficiencies), and which one each role takes. Team colors are also told
// apart by shape on the pitch (circle vs. square), never by color alone.

export const kOkabeIto = {
  black: '#000000',
  orange: '#E69F00',
  sky_blue: '#56B4E9',
  green: '#009E73',
  yellow: '#F0E442',
  blue: '#0072B2',
  vermillion: '#D55E00',
  purple: '#CC79A7',
};

export const kTeamColor = { left: kOkabeIto.blue, right: kOkabeIto.orange };

// Series colors for charts, in order; past eight, charts add dash patterns.
export const kSeries = [
  kOkabeIto.blue, kOkabeIto.orange, kOkabeIto.green, kOkabeIto.vermillion,
  kOkabeIto.purple, kOkabeIto.sky_blue, kOkabeIto.yellow, kOkabeIto.black,
];

export const kDashes = ['', '6 3', '2 3'];

export const kTraffic = { sent: kOkabeIto.blue, heard: kOkabeIto.green, blocked: kOkabeIto.vermillion };

export const kStatusClass = {
  starting: 'st-pending', running: 'st-running', finished: 'st-done', stopped: 'st-done',
  failed: 'st-bad', aborted: 'st-bad',
};
