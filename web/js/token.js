// The bearer token for the manager's API, asked from the person once (when a
// call answers 401) and kept in sessionStorage for this tab only.

const kKey = 'hamr-token';
let pending = null;

// token() returns the stored token or '' when none was given.
export function token() {
  return sessionStorage.getItem(kKey) || '';
}

// ask_token(reason) opens the token dialog (one at a time: concurrent callers
// share the same answer). Resolves to the new token, or null when the person
// cancels; a given token is stored.
export function ask_token(reason) {
  if (pending) return pending;
  const dialog = document.getElementById('token-dialog');
  const input = document.getElementById('token-input');
  const title = document.getElementById('token-title');
  title.textContent = reason === 'auth.invalid' ? 'The token was refused' : 'Access token needed';
  input.value = '';
  pending = new Promise((resolve) => {
    dialog.addEventListener('close', () => {
      pending = null;
      const value = input.value.trim();
      if (dialog.returnValue === 'ok' && value) {
        sessionStorage.setItem(kKey, value);
        resolve(value);
      } else {
        resolve(null);
      }
    }, { once: true });
    dialog.returnValue = '';
    dialog.showModal();
    input.focus();
  });
  return pending;
}
