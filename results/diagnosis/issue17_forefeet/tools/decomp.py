import sys, yaml; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
def params(path):
    y=yaml.safe_load(open(path)); return {k:v['value'] for k,v in y['parameters'].items()}, y['options']
BW=3.9978*9.81
def ee_terms(d,P,leg):
    """Stance-law EE terms predicted for row k from row k-1 (1 ms data)."""
    c=contra[leg]; s=-1 if leg[0]=='L' else 1
    dt=d['t'][1]-d['t'][0]
    roll=d['torso_roll']; pitch=d['torso_pitch']
    rr=np.r_[0,np.diff(roll)/dt]; pr=np.r_[0,np.diff(pitch)/dt]
    l=d[leg+'_EE_l_ce_norm']; v=np.r_[0,np.diff(l)/dt]
    T={}
    T['const']=np.full(len(l),P['S0_EE']+P['C_EE'])
    T['F_A']=P['G_EE_F']*d[c+'_grf']/BW
    T['roll']=P['G_tilt_roll']*s*roll; T['roll_rate']=P['G_tilt_roll_rate']*s*rr
    T['pitch']=P['G_tilt_pitch']*pitch; T['pitch_rate']=P['G_tilt_pitch_rate']*pr
    T['post_L']=P['G_stance_L']*(l-1-P['lambda_stance_EE']); T['post_V']=P['G_stance_V']*v
    # shift: stim at row k uses row k-1
    for k in T: T[k]=np.r_[T[k][0],T[k][:-1]]
    tot=sum(T.values()); T['pred']=np.clip(tot,0.01,1)
    return T
if __name__=='__main__':
    d=get(sys.argv[1]); P,O=params(sys.argv[2]); leg=sys.argv[3]; t0,t1=float(sys.argv[4]),float(sys.argv[5])
    T=ee_terms(d,P,leg); t=d['t']
    m=(t>=t0)&(t<=t1)&(d[leg+'_swing_law']<0.5)
    err=np.abs(T['pred'][m]-d[leg+'_EE_stim'][m])
    print('check: |pred-stim| mean %.4f max %.4f over %d stance samples'%(err.mean(),err.max(),m.sum()))
    step=int(sys.argv[6]) if len(sys.argv)>6 else 5
    keys=['const','F_A','roll','roll_rate','pitch','pitch_rate','post_L','post_V','pred']
    print('      t '+' '.join('%9s'%k for k in keys)+'      stim')
    for i in np.nonzero((t>=t0)&(t<=t1))[0][::step]:
        print('%.3f '%t[i]+' '.join('%9.3f'%T[k][i] for k in keys)+' %9.3f sl=%d'%(d[leg+'_EE_stim'][i],d[leg+'_swing_law'][i]))
